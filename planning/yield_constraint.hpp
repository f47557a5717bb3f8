#pragma once
/// \file Stall priority, planner side: the hard constraint of a plan that must keep clear of the published
/// trajectories of the vehicles it yields to (PlanRequest::yield_to), shared by AHA and WHCA*.
#include <span>

#include "planning/search_engine.hpp"
#include "src/core/hub.hpp"

namespace hw {

/// Extra cost of a step that meets a vehicle the planner yields to, s: larger than any other cost of a plan, so
/// such a step is taken only when nothing else is left within the search bound.
inline constexpr double kYieldBlocked = 1e7;

/// How a yield conflict is tested: the window and the widening of the stays.
struct YieldTest {
  double window = 20.0;     ///< steps starting later than this after the plan's start are never in conflict, s
  double margin = 0.5;      ///< both stays are widened by this before the overlap test, s
  double final_hold = 2.0;  ///< a final rest of a vehicle yielded to is taken to last this long, s
  int start = -1;           ///< the planning vehicle's start cell (dense): staying in it or leaving it within
                            ///< kYieldGrace of the start never conflicts (it is there already; the other waits)
};

/// Stays in the planning vehicle's start cell that begin this soon after the start are exempt from the yield test, s.
inline constexpr double kYieldGrace = 2.0;

/// True if vehicle `self`, taking step q (times relative to `now`, s), meets a vehicle of `yield_to` in q.to (its
/// published stay there, or the cell reserved by it at planning time), or, for a move, leaves q.from while one of
/// them already needs it. A move occupies its cell from one cell-time before the centre is reached.
bool yield_conflict(const Hub& hub, std::span<const int> yield_to, const Limits& lim, const YieldTest& test, int self,
                    double now, const StepQuery& q);

}  // namespace hw
