#pragma once
/// \file `--set dotted.key=value` overrides of a scenario, applied to its YAML tree before it is read. Part of the
/// scenario loader (scenario.cpp); parse_override is declared in scenario.hpp.
#include <yaml-cpp/yaml.h>

#include <vector>

#include "src/core/scenario.hpp"

namespace hw {

/// Applies `overrides` in order to `root` (missing maps on the way are created) and returns every node they
/// added, so that errors in them are reported as coming from the command line; throws InputError (file "--set")
/// on an empty key component, an unparsable value or a path through a non-map.
std::vector<YAML::Node> apply_overrides(YAML::Node root, const std::vector<Override>& overrides);

}  // namespace hw
