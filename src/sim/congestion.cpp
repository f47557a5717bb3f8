#include "src/sim/congestion.hpp"

#include <cmath>

namespace hw {

void CongestionField::update(const SimModel& m, WorldState& w, std::span<const int> cell_of_vehicle) {
  const double decay = std::exp(-m.sc.hub_period / m.opt.congestion_tau);
  stopped_in_.assign(m.grid.cells(), 0);
  for (int v = 0; v < m.sc.vehicle_count; ++v)
    if (std::abs(w.states[v].v) <= m.rest_tol) stopped_in_[cell_of_vehicle[v]] = 1;
  std::span<double> c = w.hub.congestion_mut();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double target = stopped_in_[k] ? m.opt.congestion_c_max : 0.0;
    c[k] = target + (c[k] - target) * decay;
  }
}

}  // namespace hw
