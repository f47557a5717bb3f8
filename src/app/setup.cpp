#include "src/app/setup.hpp"

#include "physics/dynamics_factory.hpp"
#include "planning/planner_factory.hpp"

namespace hw {

void add_scenario_options(CLI::App* cmd, RunOptions& o, bool with_duration) {
  cmd->add_option("--planner", o.planner, "Planner (overrides planner.name): astar, myopic, rba, fha, aha, whca");
  cmd->add_option("--dynamics", o.dynamics, "Dynamics backend (overrides dynamics): ideal, box2d");
  cmd->add_option("--vehicles", o.vehicles, "Number of vehicles with random starts (overrides vehicles.count)");
  if (with_duration) {
    cmd->add_option("--duration", o.duration, "Simulated time, s (overrides duration)");
    cmd->add_option("--warmup", o.warmup, "Average speed, throughput and CPU over [S, end] only (overrides warmup), s")
        ->check(CLI::NonNegativeNumber);
  }
  cmd->add_option("--seed", o.seed, "Random seed (overrides seed)");
  cmd->add_option("--set", o.sets, "Override any scenario key: --set dotted.key=value (repeatable)");
}

std::vector<Override> overrides_of(const RunOptions& o) {
  std::vector<Override> out;
  if (!o.planner.empty()) out.push_back({"planner.name", o.planner});
  if (!o.dynamics.empty()) out.push_back({"dynamics", o.dynamics});
  if (o.vehicles >= 0) out.push_back({"vehicles.count", std::to_string(o.vehicles)});
  if (o.duration >= 0) out.push_back({"duration", std::to_string(o.duration)});
  if (o.seed >= 0) out.push_back({"seed", std::to_string(o.seed)});
  if (o.warmup >= 0) out.push_back({"warmup", std::to_string(o.warmup)});
  for (const auto& s : o.sets) out.push_back(parse_override(s));
  return out;
}

Scenario load_with_options(const std::string& path, const RunOptions& o) {
  return load_scenario(path, planner_catalog(), overrides_of(o));
}

std::unique_ptr<Simulator> make_simulator(const Scenario& sc) {
  PlannerOptions opt;
  auto planner = make_planner(sc, opt);
  DynamicsDef def;
  def.grid = sc.make_grid();
  def.limits = sc.limits;
  def.footprint = sc.footprint;
  def.dt = sc.dt;
  def.seed = sc.seed;
  auto dyn = make_dynamics(sc.dynamics, def, sc.physics, sc.file, sc.dynamics_line, sc.dynamics_col);
  return std::make_unique<Simulator>(sc, std::move(planner), opt, std::move(dyn));
}

}  // namespace hw
