#pragma once
/// \file Plain time-optimal A* over discrete states (cell, R) that ignores other vehicles (baseline).
#include "planning/search_engine.hpp"
#include "src/core/planner.hpp"

namespace hw {

/// The baseline planner "astar": shortest time, no conflict costs (congestion costs when enabled).
class AStarPlanner final : public Planner {
 public:
  /// "astar".
  std::string_view name() const override { return "astar"; }
  /// A time-optimal path ignoring every other vehicle.
  PlanResult plan(const PlanRequest& request, const Hub& hub) override;

 private:
  SearchEngine engine_;
  SearchResult result_;
};

}  // namespace hw
