#pragma once
/// \file `highways sweep`: every combination of a sweep file's values as parallel runs, results.csv and plots;
/// `--emit-jobs` writes the runs as shell commands (GNU parallel, Slurm) and `--merge` collects their JSON.
#include <CLI/CLI.hpp>

namespace hw {

/// Registers the `sweep` subcommand on the app; the callback sets `exit_code`.
void add_sweep_command(CLI::App& app, int& exit_code);

}  // namespace hw
