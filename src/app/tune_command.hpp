#pragma once
/// \file `highways tune`: coordinate-wise line search of planner parameters on mean average speed over seeds;
/// writes a YAML fragment (a `planner: {NAME: {...}}` block) and a Table-1-style Markdown table.
#include <CLI/CLI.hpp>

namespace hw {

/// Registers the `tune` subcommand on the app; the callback sets `exit_code`.
void add_tune_command(CLI::App& app, int& exit_code);

}  // namespace hw
