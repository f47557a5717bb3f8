#pragma once
// Helpers for simulator tests: build a simulator from inline YAML (as MuJoCo's tests build models from strings).
#include <memory>
#include <string>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"
#include "src/core/scenario.hpp"

namespace hw::test {

/// A simulator for the scenario given as YAML text.
inline std::unique_ptr<Simulator> sim_from_yaml(const std::string& yaml, const std::vector<Override>& o = {}) {
  return make_simulator(parse_scenario(yaml, "<test>", planner_catalog(), o));
}

}  // namespace hw::test
