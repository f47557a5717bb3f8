#pragma once
/// \file The `faults:` section of a scenario: scheduled and random vehicle failures, inactivity after missions, a
/// late hub, lost messages and rogue vehicles (`faults.rogue`). Part of the scenario loader (scenario.cpp).
#include <yaml-cpp/yaml.h>

#include "src/core/scenario.hpp"
#include "src/core/yaml_reader.hpp"

namespace hw {

/// Reads `faults:` into `sc.faults`; needs `sc.vehicle_count` (failures name vehicles by index) and `sc.limits`
/// (no_brakes rogues need finite acceleration).
void parse_faults(const YamlReader& rd, YAML::Node root, Scenario& sc);

}  // namespace hw
