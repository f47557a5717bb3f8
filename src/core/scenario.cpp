#include "src/core/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <set>

#include "src/core/input_error.hpp"
#include "src/core/scenario_faults.hpp"
#include "src/core/scenario_fleet.hpp"
#include "src/core/scenario_floor.hpp"
#include "src/core/scenario_overrides.hpp"
#include "src/core/scenario_sections.hpp"
#include "src/core/text_file.hpp"
#include "src/core/yaml_reader.hpp"

namespace hw {
namespace {

const std::set<std::string> kTopKeys = {"grid", "vehicles", "limits", "hub", "physics", "dynamics", "planner",
                                        "seed", "duration", "warmup", "outputs", "map", "missions", "faults", "monitor"};

/// Reads every section of the scenario `root`, in an order where each section finds what it depends on.
Scenario parse_root(YAML::Node root, const YamlReader& rd, const PlannerCatalog& planners) {
  if (!root || root.IsNull()) throw InputError(rd.file(), 1, 1, "empty scenario: expected a map with at least 'grid'");
  if (!root.IsMap()) rd.fail(root, "a scenario must be a YAML map of sections (grid, vehicles, ...)");
  rd.check_keys(root, kTopKeys, "the scenario");
  Scenario sc;
  sc.file = rd.file();
  const Floor floor = parse_floor(rd, root, sc);  // grid: or map:
  parse_missions(rd, root, sc);
  parse_vehicles(rd, root, floor, sc);
  parse_limits(rd, root, sc);
  parse_hub(rd, root, sc);
  parse_physics(rd, root, sc);
  parse_dynamics(rd, root, sc);
  parse_planner(rd, root, planners, sc);
  parse_run(rd, root, sc);
  parse_faults(rd, root, sc);
  parse_monitor(rd, root, sc);
  parse_outputs(rd, root, sc);
  check_reachable(rd, root, floor, sc);
  return sc;
}

}  // namespace

ParamSet PlannerDef::effective(const std::string& which) const {
  auto it = blocks.find(which);
  return it == blocks.end() ? common : common.merged(it->second);
}

Grid Scenario::make_grid() const {
  return Grid(grid_size, grid_height > 0 ? grid_height : grid_size, wrap, blocked);
}

Scenario parse_scenario(const std::string& yaml, const std::string& name, const PlannerCatalog& planners,
                        const std::vector<Override>& overrides) {
  YAML::Node root = load_yaml(yaml, name);
  if (!overrides.empty()) {
    if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw InputError(name, 1, 1, "a scenario must be a YAML map of sections (grid, vehicles, ...)");
  }
  const YamlReader rd(name, apply_overrides(root, overrides));
  try {
    return parse_root(root, rd, planners);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

Scenario load_scenario(const std::string& path, const PlannerCatalog& planners, const std::vector<Override>& overrides) {
  const std::string text = read_text_file(path, "scenario file");
  if (text.find('\0') != std::string::npos) throw InputError(path, 1, 1, "binary data: not a YAML scenario");
  return parse_scenario(text, path, planners, overrides);
}

}  // namespace hw
