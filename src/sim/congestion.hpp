#pragma once
/// \file The congestion field (paper Sec. 5): per cell, dc/dt = (-c + c_max * c_in) / tau with c_in = 1 while a
/// stopped vehicle is in the cell. The levels live in the hub (`w.hub.congestion()`), where planners read them.
#include <cstdint>
#include <span>
#include <vector>

#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// Integrates the congestion levels once per hub round.
class CongestionField {
 public:
  /// Advances every cell's level exactly over one hub period with c_in held constant; `cell_of_vehicle` is the
  /// cell (dense) each vehicle's centre is in.
  void update(const SimModel& m, WorldState& w, std::span<const int> cell_of_vehicle);

 private:
  std::vector<std::uint8_t> stopped_in_;  // scratch: per cell, a stopped vehicle is in it
};

}  // namespace hw
