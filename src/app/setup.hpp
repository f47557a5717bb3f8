#pragma once
/// \file Builds a ready-to-run Simulator from a scenario: planner and dynamics from their factories.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "src/core/scenario.hpp"
#include "src/sim/simulator.hpp"

namespace hw {

/// Command-line choices that override the scenario file (empty / negative = keep the file's value).
struct RunOptions {
  std::string planner;               ///< --planner
  std::string dynamics;              ///< --dynamics
  long vehicles = -1;                ///< --vehicles
  double duration = -1;              ///< --duration, s
  long long seed = -1;               ///< --seed
  double warmup = -1;                ///< --warmup, s (sets `warmup`)
  std::vector<std::string> sets;     ///< --set key=value
};

/// Registers --planner, --dynamics, --vehicles, [--duration,] --seed and --set on a subcommand.
void add_scenario_options(CLI::App* cmd, RunOptions& o, bool with_duration = true);

/// Overrides implied by the options, in the order they apply (named options first, then --set).
std::vector<Override> overrides_of(const RunOptions& o);

/// Loads the scenario with overrides; throws InputError.
Scenario load_with_options(const std::string& path, const RunOptions& o);

/// A simulator for the scenario; throws InputError for an unknown planner/backend or bad parameters.
std::unique_ptr<Simulator> make_simulator(const Scenario& sc);

}  // namespace hw
