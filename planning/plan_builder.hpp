#pragma once
/// \file Turns a search result into a PlanResult with a trajectory timed by the timing model.
#include "planning/search_engine.hpp"
#include "src/core/planner.hpp"

namespace hw {

/// PlanResult of a search from `req`: the trajectory starts at req.now from req.start (empty when not found).
PlanResult to_plan_result(const Grid& grid, const PlanRequest& req, const SearchResult& sr);

/// Congestion level (s) a planner adds for entering cell `to` with decision d (moves only); 0 without congestion.
inline double congestion_cost(const Hub& hub, int to, Decision d) {
  return is_move(d) ? hub.congestion()[to] : 0.0;
}

}  // namespace hw
