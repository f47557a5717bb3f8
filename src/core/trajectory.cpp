#include "src/core/trajectory.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "src/core/bang_bang.hpp"

namespace hw {

double turn_time(const Limits& lim) {
  if (lim.unit_time) return 1.0;  // unit-time mode: every 90-degree turn takes one time unit
  return rest_to_rest_time(0.5 * std::numbers::pi, Axis1D{lim.omega_max, lim.alpha_max});
}

bool ends_leg(const Trajectory& tr, std::size_t k) {
  return k + 1 >= tr.steps.size() || tr.steps[k + 1].d != tr.steps[k].d;
}

void retime(Trajectory& tr, double t0, const Limits& lim) {
  const Axis1D lin{lim.v_max, lim.unit_time ? std::numeric_limits<double>::infinity() : lim.u_max};
  const double t_turn = turn_time(lim);
  double t = t0;
  std::size_t k = 0;
  while (k < tr.steps.size()) {
    TrajStep& st = tr.steps[k];
    st.t = t;
    if (is_move(st.d)) {
      // A leg of n equal moves from rest to rest; spread its time over the cells.
      std::size_t end = k;
      while (!ends_leg(tr, end)) ++end;
      const int n = static_cast<int>(end - k + 1);
      const double total = rest_to_rest_time(n, lin);
      const double extra = total - n / lim.v_max;  // acceleration + deceleration overhead
      for (std::size_t m = k; m <= end; ++m) {
        tr.steps[m].t = t;
        double dt = 1.0 / lim.v_max;
        if (m == k) dt += 0.5 * extra;
        if (m == end) dt += 0.5 * extra;
        t += dt;
      }
      k = end + 1;
      continue;
    }
    if (st.d == Decision::Rot) t += t_turn;
    if (st.d == Decision::Wait && k + 1 < tr.steps.size()) t += st.wait;
    ++k;
  }
}

Trajectory make_trajectory(const Grid& grid, DiscreteState start, double t0, const std::vector<Decision>& decisions,
                           const std::vector<double>& waits, const Limits& lim) {
  Trajectory tr;
  tr.steps.reserve(decisions.size() + 1);
  DiscreteState s = start;
  std::size_t wi = 0;
  for (Decision d : decisions) {
    TrajStep st{s, 0.0, d, 0.0};
    if (d == Decision::Wait) st.wait = wi < waits.size() ? waits[wi++] : 0.0;
    tr.steps.push_back(st);
    if (auto n = transition(grid, s, d)) s = *n;
  }
  tr.steps.push_back({s, 0.0, Decision::Wait, 0.0});
  retime(tr, t0, lim);
  return tr;
}

}  // namespace hw
