#pragma once
/// \file `highways run`: simulate one scenario, print a summary, optionally write the run JSON.
#include <CLI/CLI.hpp>

namespace hw {

/// Registers the `run` subcommand on the app; the callback sets `exit_code`.
void add_run_command(CLI::App& app, int& exit_code);

}  // namespace hw
