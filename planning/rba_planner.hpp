#pragma once
/// \file The Reservation Based Algorithm (paper Eq. 4-5) and, with one-way lanes, the Fixed Highways Algorithm.
#include <cstdint>
#include <optional>

#include "planning/fha_lanes.hpp"
#include "planning/search_engine.hpp"
#include "src/core/planner.hpp"

namespace hw {

/// "rba" / "fha": A* over sigma with penalty delta-hat for entering a cell in another vehicle's reserved area,
/// counted only within Manhattan distance e-hat of the start; "fha" also keeps to the one-way lanes.
class RbaPlanner final : public Planner {
 public:
  /// A planner with penalty `delta` (s) and estimation horizon `horizon` (cells); `one_way` makes it FHA with the
  /// paper's parity lanes.
  RbaPlanner(double delta, double horizon, bool one_way)
      : delta_(delta), horizon_(horizon), rule_(one_way ? std::optional<LaneRule>(LaneRule::Parity) : std::nullopt) {}
  /// FHA with the lanes of `rule` (built from the hub's grid at the first plan).
  RbaPlanner(double delta, double horizon, LaneRule rule) : delta_(delta), horizon_(horizon), rule_(rule) {}
  /// "rba" or "fha".
  std::string_view name() const override { return rule_ ? "fha" : "rba"; }
  /// Shortest time with delta-hat for each nearby reserved cell entered.
  PlanResult plan(const PlanRequest& request, const Hub& hub) override;

 private:
  double delta_;
  double horizon_;
  std::optional<LaneRule> rule_;  // one-way lanes (FHA), none for RBA
  LaneCache lanes_;
  SearchEngine engine_;
  SearchResult result_;
};

}  // namespace hw
