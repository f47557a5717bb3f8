#pragma once
/// \file The myopic planner (paper Eq. 3): penalty delta-hat for entering a cell another vehicle occupies now.
#include "planning/search_engine.hpp"
#include "src/core/planner.hpp"

namespace hw {

/// "myopic": A* over sigma with a penalty on cells occupied by other vehicles at planning time.
class MyopicPlanner final : public Planner {
 public:
  /// A myopic planner with penalty `delta` (s).
  explicit MyopicPlanner(double delta) : delta_(delta) {}
  /// "myopic".
  std::string_view name() const override { return "myopic"; }
  /// Shortest time with delta-hat added for each occupied cell entered.
  PlanResult plan(const PlanRequest& request, const Hub& hub) override;

 private:
  double delta_;
  SearchEngine engine_;
  SearchResult result_;
};

}  // namespace hw
