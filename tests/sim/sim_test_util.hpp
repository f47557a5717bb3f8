#pragma once
// Helpers for simulator tests: build a simulator from inline YAML (as MuJoCo's tests build models from strings).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "planning/planner_factory.hpp"
#include "src/app/setup.hpp"
#include "src/core/scenario.hpp"
#include "src/sim/sim_model.hpp"
#include "src/sim/world_state.hpp"

namespace hw::test {

/// A simulator for the scenario given as YAML text.
inline std::unique_ptr<Simulator> sim_from_yaml(const std::string& yaml, const std::vector<Override>& o = {}) {
  return make_simulator(parse_scenario(yaml, "<test>", planner_catalog(), o));
}

/// A scenario's model and a world state with every vehicle standing at rest on its start cell, bound for its first
/// target, holding that cell at the hub (no plans, no simulator): for tests of one sim component at a time.
struct StandingFleet {
  Scenario sc;         ///< the scenario, from inline YAML
  Grid grid;           ///< its grid
  PlannerOptions opt;  ///< planner options (defaults; tests set fields before use)
  SimModel m;          ///< the model (refers to sc, grid, opt)
  WorldState w;        ///< the world state
  /// Builds the fleet of the scenario given as YAML text.
  explicit StandingFleet(const char* yaml)
      : sc(parse_scenario(yaml, "<test>", planner_catalog(), {})),
        grid(sc.make_grid()),
        m{sc, grid, opt},
        w(grid, sc.vehicle_count) {
    std::vector<int> cells;
    for (int v = 0; v < sc.vehicle_count; ++v) {
      const Cell c = sc.vehicles[v].start;
      w.states[v] = {cell_centre(c.i), cell_centre(c.j), 0.0, 0.0, 0.0};
      w.vehicles[v].has_target = true;
      w.vehicles[v].target = sc.vehicles[v].targets[0];
      const int k = grid.index(c);
      w.hub.request(v, std::span<const int>(&k, 1));
      cells.push_back(k);
    }
    w.hub.set_occupants(cells);
  }
};

}  // namespace hw::test
