#pragma once
/// \file Creates planners by name and resolves their parameters from the scenario.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "src/core/planner.hpp"
#include "src/core/scenario.hpp"

namespace hw {

/// Names of the available planners.
std::vector<std::string> planner_names();

/// Parameters the planner `name` accepts (its own plus the shared options); empty for unknown names.
std::vector<ParamSpec> planner_specs(const std::string& name);

/// Every planner with its parameters (planner_names() and planner_specs()), for the scenario loader.
const PlannerCatalog& planner_catalog();

/// The planner chosen by the scenario, with validated parameters; throws InputError on an unknown name
/// or a bad or unknown parameter. Fills `options` with the shared options.
std::unique_ptr<Planner> make_planner(const Scenario& sc, PlannerOptions& options);

}  // namespace hw
