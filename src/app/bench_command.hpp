#pragma once
/// \file `highways bench`: the Table 2 analogue (simulated time / wall time per planner and backend on one
/// scenario, peak memory, all in one process) and a scaling series over grid sizes at fixed density.
#include <CLI/CLI.hpp>

namespace hw {

/// Registers the `bench` subcommand on the app; the callback sets `exit_code`.
void add_bench_command(CLI::App& app, int& exit_code);

}  // namespace hw
