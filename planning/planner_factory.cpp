#include "planning/planner_factory.hpp"

#include <limits>

#include "planning/aha_planner.hpp"
#include "planning/astar_planner.hpp"
#include "planning/fha_lanes.hpp"
#include "planning/myopic_planner.hpp"
#include "planning/rba_planner.hpp"
#include "planning/whca_planner.hpp"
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
      {"iterative.step", 0.0, 0.0, 1.0,
       "factor added to the conflict costs each round (0: 1/(rounds-1)); the last round uses the full costs"},
  };
  return specs;
}

// The stall-priority keys of the planners that take them (aha, whca), after their own keys.
std::vector<ParamSpec> with_stall_specs(std::vector<ParamSpec> specs) {
  specs.insert(specs.end(), {
      {"priority_after", 10.0, 0.0, 1e6,
       "stall priority: a vehicle that has not got closer to its target for this long gets priority, s (0: off)"},
      {"priority_max", static_cast<double>(kDefaultPriorityMax), 1.0, 1000.0,
       "stall priority: at most this many vehicles hold priority at once (the oldest)"},
      {"priority_release", 0.0, 0.0, 1e6,
       "stall priority: a vehicle that got closer to its target within this long (not yet its best) gets none, s (0: off)"},
      {"priority_mission_after", 0.0, 0.0, 1e6,
       "stall priority: a vehicle on its current mission this long also gets priority until it arrives, s (0: off)"},
      {"group_replan", 0.0, 0.0, 1.0,
       "joint windowed re-plan of the vehicles around a vehicle stuck 20 s (unit time only): on (1/true) or off (0/false)"},
  });
  return specs;
}

const std::vector<ParamSpec>& own_specs(const std::string& name) {
  static const std::vector<ParamSpec> none;
  static const std::vector<ParamSpec> myopic = {
      {"delta", 6.0, 0.0, 1e6, "delta-hat: cost of entering a cell another vehicle occupies at planning time, s"},
  };
  static const std::vector<ParamSpec> rba = {
      {"delta", 6.0, 0.0, 1e6, "delta-hat: cost of entering a cell in another vehicle's reserved area, s"},
      {"horizon", 3.0, 0.0, kInf, "e-hat: reserved cells count only within this Manhattan distance of the start, cells"},
  };
  static const std::vector<ParamSpec> aha = with_stall_specs({
      {"delta_h", 8.0, 0.0, 1e6, "cost of a predicted head-to-head encounter, s"},
      {"delta_s", 4.0, 0.0, 1e6, "cost of a predicted head-to-side encounter (perpendicular crossing), s"},
      {"delta_block", 4.0, 0.0, 1e6, "cost of a predicted encounter with a vehicle standing, waiting or turning (or doing so oneself), s"},
      {"delta_0", 0.0, 0.0, 1e6, "cost of a predicted head-to-back encounter (same direction), s"},
      {"time_tol", 0.5, 0.0, 100.0, "stays in one cell conflict if they overlap after widening by this, s"},
      {"wait_step", 1.0, 0.05, 100.0, "length of one planned Wait and width of the search's time buckets, s"},
      {"horizon", 20.0, 0.0, 1000.0, "encounters are priced and waits planned only this far ahead, s"},
      {"final_hold", 2.0, 0.0, 1e6, "how long a vehicle at the end of its trajectory is assumed to stay, s"},
      {"max_expansions", 20000.0, 100.0, 1e9, "search bound in expanded nodes; beyond it the vehicle waits, retries"},
      {"lane_cost", 0.0, 0.0, 1e6,
       "lane prior: extra cost of a move against the one-way lane FHA would use in that cell, s (0: off)"},
      {"lane_cost_rows", -1.0, -1.0, 1e6,
       "lane prior on moves along a row (E/W) against the lane, s (-1: lane_cost; 0: rows two-way, columns only)"},
      {"passage_rule", 0.0, 0.0, 1000.0,
       "one-cell passages: do not enter one another vehicle's plan uses the other way within this long, s (0: off)"},
  });
  if (name == "myopic") return myopic;
  if (name == "rba" || name == "fha") return rba;
  static const std::vector<ParamSpec> whca = with_stall_specs({
      {"window", 30.0, 0.0, 1000.0, "W: other vehicles' trajectories are hard constraints this far ahead, s"},
      {"period", 0.0, 0.0, 1e6, "re-plan period: a plan ends at its first break point after this long, s (0: off)"},
      {"margin", 0.5, 0.0, 100.0, "stays in one cell conflict if they overlap after widening by this, s"},
      {"wait_step", 1.0, 0.05, 100.0, "length of one planned Wait and width of the search's time buckets, s"},
      {"final_hold", 2.0, 0.0, 1e6, "how long a vehicle at the end of its trajectory is assumed to stay, s"},
      {"reserved_hold", 1.0, 0.0, 1e6, "cells reserved by others at planning time count as taken this long, s"},
      {"max_expansions", 20000.0, 100.0, 1e9, "search bound; beyond it the vehicle takes the plain shortest path"},
      {"passage_rule", 0.0, 0.0, 1000.0,
       "one-cell passages: do not enter one another vehicle's plan uses the other way within this long, s (0: off)"},
  });
  if (name == "aha") return aha;
  if (name == "whca") return whca;
  return none;
}

// The cells FHA's lanes must lead to: the map's endpoints when targets are drawn from them, else every free cell;
// and every explicit target.
std::vector<int> fha_targets(const Scenario& sc, const Grid& grid) {
  std::vector<int> t;
  if (sc.targets == TargetCells::Endpoints && !sc.endpoints.empty()) {
    t = sc.endpoints;
  } else {
    for (int c = 0; c < grid.cells(); ++c)
      if (!grid.blocked(grid.cell(c))) t.push_back(c);
  }
  for (const VehicleDef& v : sc.vehicles)
    for (const Cell& c : v.targets)
      if (grid.inside(c) && !grid.blocked(c)) t.push_back(grid.index(c));
  return t;
}

}  // namespace

std::vector<std::string> planner_names() { return {"astar", "myopic", "rba", "fha", "aha", "whca"}; }

std::vector<ParamSpec> planner_specs(const std::string& name) {
  bool known = false;
  for (const auto& n : planner_names()) known = known || n == name;
  if (!known) return {};
  std::vector<ParamSpec> specs = own_specs(name);
  specs.insert(specs.end(), shared_specs().begin(), shared_specs().end());
  return specs;
}

const PlannerCatalog& planner_catalog() {
  static const PlannerCatalog catalog = [] {
    PlannerCatalog c;
    for (const std::string& n : planner_names()) c.planners.push_back({n, planner_specs(n)});
    return c;
  }();
  return catalog;
}

std::unique_ptr<Planner> make_planner(const Scenario& sc, PlannerOptions& options) {
  const std::string& name = sc.planner.name;
  const std::string where = sc.planner.line > 0 ? sc.file : sc.file + " (command line)";
  bool known = false;
  for (const auto& n : planner_names()) known = known || n == name;
  if (!known) {
    std::string list;
    for (const auto& n : planner_names()) list += (list.empty() ? "" : ", ") + n;
    throw InputError(where, sc.planner.line, sc.planner.col, "unknown planner '" + name + "' (known: " + list + ")");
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
  options.iterative_step = get("iterative.step");
  const bool stall_priority = name == "aha" || name == "whca";  // the planners that take stall priority's keys
  options.priority_after = stall_priority ? get("priority_after") : 0.0;
  if (stall_priority) {
    options.priority_max = static_cast<int>(get("priority_max"));
    options.priority_release = get("priority_release");
    options.priority_mission_after = get("priority_mission_after");
    options.group_replan = get("group_replan") != 0.0;
  }
  if (name == "myopic") return std::make_unique<MyopicPlanner>(get("delta"));
  if (name == "rba") return std::make_unique<RbaPlanner>(get("delta"), get("horizon"), false);
  if (name == "fha") {
    if (sc.wrap && sc.grid_size % 2 != 0)
      throw InputError(where, sc.planner.line, sc.planner.col,
                       "planner 'fha' needs an even grid size on a torus (one-way lanes alternate by parity), got " +
                           std::to_string(sc.grid_size));
    const Grid grid = sc.make_grid();
    LaneGap gap;
    const std::optional<LaneRule> rule = choose_lane_rule(grid, fha_targets(sc, grid), &gap);
    if (!rule) {
      const Cell a = grid.cell(gap.from), b = grid.cell(gap.target);
      throw InputError(where, sc.planner.line, sc.planner.col,
                       "planner 'fha': no one-way lane layout serves this floor: under the lanes derived from the map, "
                       "target [" + std::to_string(b.i) + ", " + std::to_string(b.j) +
                           "] cannot be reached from free cell [" + std::to_string(a.i) + ", " + std::to_string(a.j) +
                           "] (a dead end or a one-cell passage needs two-way traffic)");
    }
    return std::make_unique<RbaPlanner>(get("delta"), get("horizon"), *rule);
  }
  if (name == "aha") {
    AhaParams a;
    a.delta_h = get("delta_h");
    a.delta_s = get("delta_s");
    a.delta_block = get("delta_block");
    a.delta_0 = get("delta_0");
    a.time_tol = get("time_tol");
    a.wait_step = get("wait_step");
    a.horizon = get("horizon");
    a.final_hold = get("final_hold");
    a.max_expansions = static_cast<long>(get("max_expansions"));
    a.lane_cost = get("lane_cost");
    a.lane_cost_rows = get("lane_cost_rows");
    a.passage_rule = get("passage_rule");
    if (a.lane_cost <= 0.0 && a.lane_cost_rows <= 0.0) return std::make_unique<AhaPlanner>(a);
    // The lanes FHA would use here; a soft prior need not keep every target reachable, so a floor no layout
    // serves still gets the map's aisles.
    const Grid grid = sc.make_grid();
    const std::optional<LaneRule> rule = choose_lane_rule(grid, fha_targets(sc, grid));
    return std::make_unique<AhaPlanner>(a, rule ? *rule : (grid.has_obstacles() ? LaneRule::Aisles : LaneRule::Parity));
  }
  if (name == "whca") {
    WhcaParams w;
    w.window = get("window");
    w.period = get("period");
    w.margin = get("margin");
    w.wait_step = get("wait_step");
    w.final_hold = get("final_hold");
    w.reserved_hold = get("reserved_hold");
    w.max_expansions = static_cast<long>(get("max_expansions"));
    w.passage_rule = get("passage_rule");
    return std::make_unique<WhcaPlanner>(w);
  }
  return std::make_unique<AStarPlanner>();
}

}  // namespace hw
