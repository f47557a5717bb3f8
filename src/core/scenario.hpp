#pragma once
/// \file The constant model of a run: grid, fleet, limits, timing, planner choice, read from YAML.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "src/core/discrete.hpp"
#include "src/core/faults_def.hpp"
#include "src/core/grid.hpp"
#include "src/core/limits.hpp"
#include "src/core/param_set.hpp"
#include "src/core/planner_catalog.hpp"

namespace hw {

/// One explicitly placed vehicle.
struct VehicleDef {
  Cell start;                 ///< start cell
  Orient heading = Orient::H; ///< start orientation class
  std::vector<Cell> targets;  ///< targets visited in order, then the vehicle stays
  bool random_targets = true; ///< true when no `targets` key was given: uniform random targets forever
};

/// Where missions' targets are drawn from (`missions.targets`).
enum class TargetCells : std::uint8_t {
  Free,       ///< uniform over free cells
  Endpoints,  ///< uniform over the map's endpoint cells
};

/// Where random starts are drawn from (`missions.starts`).
enum class StartCells : std::uint8_t {
  Free,   ///< distinct uniform free cells
  Homes,  ///< distinct uniform home cells of the map
};

/// Which planner to use and its parameters.
struct PlannerDef {
  std::string name = "astar";                ///< planner name
  int line = 0;                              ///< where the name was given (1-based), 0 if defaulted
  int col = 0;                               ///< column of the name
  ParamSet common;                           ///< parameters at planner level (apply to every planner)
  std::map<std::string, ParamSet> blocks;    ///< per-planner blocks: planner name -> parameters
  /// Parameters in effect for planner `which`: common ones overridden by its block.
  ParamSet effective(const std::string& which) const;
};

/// The whole scenario (constant during a run).
struct Scenario {
  std::string file = "<inline>";     ///< where it was read from
  int grid_size = 20;                ///< L, cells (the width of a map)
  int grid_height = 0;               ///< rows of a rectangular map, cells (0 = square, grid_size)
  bool wrap = true;                  ///< torus when true
  std::vector<std::uint8_t> blocked; ///< obstacle flags per cell (j * width + i), empty = none
  std::vector<int> endpoints;        ///< endpoint cells of the map (dense indices)
  std::vector<int> homes;            ///< home cells of the map (dense indices)
  std::string map_source;            ///< "file PATH", "warehouse" or "" (plain grid)
  TargetCells targets = TargetCells::Free;  ///< missions.targets
  StartCells starts = StartCells::Free;     ///< missions.starts
  int vehicle_count = 0;             ///< number of vehicles
  std::vector<VehicleDef> vehicles;  ///< explicit vehicles (empty: random starts)
  Footprint footprint;               ///< vehicle rectangle, cells
  Limits limits;                     ///< dynamic limits
  double hub_period = 0.1;           ///< h: time between hub rounds, s
  double dt = 0.01;                  ///< physics step, s
  std::string dynamics = "box2d";    ///< dynamics backend name (box2d rigid bodies; "ideal" for fast sweeps)
  int dynamics_line = 0;             ///< where `dynamics` was given (1-based, 0 = default)
  int dynamics_col = 0;              ///< column of `dynamics`
  ParamSet physics;                  ///< extra backend parameters (physics: block minus dt)
  PlannerDef planner;                ///< planner choice
  std::uint64_t seed = 1;            ///< random seed
  double duration = 200.0;           ///< simulated time, s
  double warmup = 0.0;               ///< `warmup`: averages (speed, throughput, CPU per s) start after it, s
  std::string json_out;              ///< outputs.json: where to write the run JSON ("" = none)
  FaultsDef faults;                  ///< injected faults (`faults:`)
  MonitorDef monitor;                ///< run monitor settings (`monitor:`)

  /// Builds the grid this scenario describes.
  Grid make_grid() const;
};

/// A command-line override "dotted.key=value".
struct Override {
  std::string key;    ///< dotted key
  std::string value;  ///< YAML text of the value
};

/// Parses "key=value" into an Override; throws InputError (file "--set") when malformed.
Override parse_override(const std::string& text);

/// Loads and validates a scenario file with overrides applied; throws InputError on any problem. `planners` are
/// the planners the scenario may name (sub-maps of `planner:` named after one are its per-planner blocks).
Scenario load_scenario(const std::string& path, const PlannerCatalog& planners,
                       const std::vector<Override>& overrides = {});

/// Validates a scenario given as YAML text (`name` is used in messages); throws InputError. See load_scenario.
Scenario parse_scenario(const std::string& yaml, const std::string& name, const PlannerCatalog& planners,
                        const std::vector<Override>& overrides = {});

}  // namespace hw
