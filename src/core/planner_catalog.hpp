#pragma once
/// \file The planners a scenario may name and the parameters each accepts. The planning registry fills it
/// (planner_catalog() in planning/planner_factory.hpp) and the app hands it to the scenario loader, so the core
/// names no planner.
#include <string>
#include <vector>

#include "src/core/param_set.hpp"

namespace hw {

/// One known planner.
struct PlannerInfo {
  std::string name;               ///< its name in `planner.name` and as a per-planner block `planner.<name>`
  std::vector<ParamSpec> params;  ///< parameters it accepts (its own and the shared ones)
};

/// The known planners, in the registry's order.
struct PlannerCatalog {
  std::vector<PlannerInfo> planners;  ///< one entry per planner

  /// The planner named `name`, or nullptr when there is none.
  const PlannerInfo* find(const std::string& name) const;
};

}  // namespace hw
