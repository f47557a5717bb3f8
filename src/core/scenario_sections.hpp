#pragma once
/// \file The small sections of a scenario, one parser each: `limits:`, `hub:`, `physics:`, `dynamics:`,
/// `planner:`, `seed:` and `duration:`, `monitor:`, `outputs:`. Part of the scenario loader (scenario.cpp).
#include <yaml-cpp/yaml.h>

#include "src/core/scenario.hpp"
#include "src/core/yaml_reader.hpp"

namespace hw {

/// Reads `limits:` (v_max, u_max, omega_max, alpha_max, or `accel: inf` for unit-time mode) into `sc.limits`.
void parse_limits(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Reads `hub:` (period, s) into `sc.hub_period`.
void parse_hub(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Reads `physics:` (dt, s, and the backend's own parameters into `sc.physics`), then checks dt <= 0.1 s and
/// that the hub period is a whole multiple of dt (so run after parse_hub).
void parse_physics(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Reads `dynamics:` (the backend name, validated when the backend is made) and where it was written.
void parse_dynamics(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Reads `planner:` (a name, or a map with `name`, common parameters and per-planner blocks) into `sc.planner`:
/// a sub-map named after a planner of `planners` is that planner's block. Parameter names and ranges are checked
/// when the planner is made.
void parse_planner(const YamlReader& rd, YAML::Node root, const PlannerCatalog& planners, Scenario& sc);

/// Reads `seed:`, `duration:` and `warmup:` (s).
void parse_run(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Reads `monitor:` (stall_after, timeline_period, s) into `sc.monitor`.
void parse_monitor(const YamlReader& rd, YAML::Node root, Scenario& sc);

/// Reads `outputs:` (json) into `sc.json_out`.
void parse_outputs(const YamlReader& rd, YAML::Node root, Scenario& sc);

}  // namespace hw
