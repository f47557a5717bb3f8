#pragma once
/// \file The fleet sections of a scenario: `missions:` (where targets and starts are drawn from) and `vehicles:`
/// (count or explicit list, footprint). Part of the scenario loader (scenario.cpp).
#include <yaml-cpp/yaml.h>

#include "src/core/scenario.hpp"
#include "src/core/scenario_floor.hpp"
#include "src/core/yaml_reader.hpp"

namespace hw {

/// Reads `missions:` (targets: free | endpoints, starts: free | homes) into `sc`; needs the floor's endpoints and
/// homes already in `sc`.
void parse_missions(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Reads the required `vehicles:` section (count or list, footprint) into `sc`: starts and targets are checked
/// against the floor (in the grid, free, reachable), the count against its free (or home) cells.
void parse_vehicles(const YamlReader& rd, YAML::Node root, const Floor& floor, Scenario& sc);

}  // namespace hw
