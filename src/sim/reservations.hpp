#pragma once
/// \file The reservation phase (paper Sec. 4.2): each vehicle asks the hub for the cells of its leg up to its
/// look-ahead, advances its aim over the cells it holds, and releases every cell its footprint and aim no longer
/// need. Requests and releases travel through the fault model (faults.hpp).
#include <vector>

#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw {

/// The look-ahead covers this many hub periods of travel at v-bar beyond the braking distance.
inline constexpr double kLookaheadRounds = 2.0;
/// Extra look-ahead beyond braking distance and travel, cells.
inline constexpr double kLookaheadMargin = 0.5;

/// How far ahead of its position a moving vehicle reserves: braking distance from v-bar, plus
/// kLookaheadRounds hub periods at v-bar, plus kLookaheadMargin, cells.
double reservation_lookahead(const Limits& lim, double hub_period);

/// Reserves for one vehicle at a time (keeps a scratch list between calls, no state).
class Reservations {
 public:
  /// Vehicle v's reservation exchange with the hub in this round (see the file comment).
  void reserve(const SimModel& m, WorldState& w, int v);
  /// A plan that starts with a turn reserves nothing new: claims the cell after the turn too for the rest of the
  /// planning phase (the reservation phase releases it again while the vehicle turns). This breaks the symmetry
  /// of a head-on re-plan for RBA (paper Fig. 7a).
  void claim_after_turn(const SimModel& m, WorldState& w, int v);

 private:
  std::vector<int> keep_;  // scratch: cells vehicle v keeps
  std::vector<int> ask_;   // scratch: cells vehicle v asks for
};

}  // namespace hw
