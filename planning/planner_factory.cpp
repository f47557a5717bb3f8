#include "planning/planner_factory.hpp"

#include <limits>

#include "planning/astar_planner.hpp"
#include "src/core/input_error.hpp"

namespace hw {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<ParamSpec>& shared_specs() {
  static const std::vector<ParamSpec> specs = {
      {"replan_after", 3.0, 0.1, 1e6, "t-hat: re-plan after this long without moving, s"},
      {"congestion.enabled", 0.0, 0.0, 1.0, "congestion avoidance on (1/true) or off (0/false)"},
      {"congestion.tau", 5.0, 1e-3, 1e6, "tau: time constant of the congestion level, s"},
      {"congestion.c_max", 2.0, 0.0, 1e6, "c_max: congestion cost of a cell holding a stopped vehicle, s"},
      {"iterative.rounds", 1.0, 1.0, 100.0, "planning rounds for vehicles that plan in the same hub round"},
  };
  return specs;
}

}  // namespace

std::vector<std::string> planner_names() { return {"astar"}; }

std::vector<ParamSpec> planner_specs(const std::string& name) {
  std::vector<ParamSpec> specs;
  if (name == "astar") specs = {};
  else return {};
  specs.insert(specs.end(), shared_specs().begin(), shared_specs().end());
  return specs;
}

std::unique_ptr<Planner> make_planner(const Scenario& sc, PlannerOptions& options) {
  const std::string& name = sc.planner.name;
  bool known = false;
  for (const auto& n : planner_names()) known = known || n == name;
  if (!known) {
    std::string list;
    for (const auto& n : planner_names()) list += (list.empty() ? "" : ", ") + n;
    throw InputError(sc.planner.line > 0 ? sc.file : sc.file + " (command line)", sc.planner.line, sc.planner.col,
                     "unknown planner '" + name + "' (known: " + list + ")");
  }
  const std::vector<ParamSpec> specs = planner_specs(name);
  sc.planner.common.check_known(shared_specs(), "'planner' (per-planner parameters go in 'planner." + name + "')");
  for (const auto& [block, ps] : sc.planner.blocks) {
    const auto bs = planner_specs(block);
    if (!bs.empty() || block == name) ps.check_known(bs, "'planner." + block + "'");
  }
  const ParamSet p = sc.planner.effective(name);
  auto get = [&](const char* key) {
    for (const ParamSpec& s : specs)
      if (std::string(s.key) == key) return p.get(s);
    return 0.0;
  };
  options.replan_after = get("replan_after");
  options.congestion = get("congestion.enabled") != 0.0;
  options.congestion_tau = get("congestion.tau");
  options.congestion_c_max = get("congestion.c_max");
  options.iterative_rounds = static_cast<int>(get("iterative.rounds"));
  (void)kInf;
  return std::make_unique<AStarPlanner>();
}

}  // namespace hw
