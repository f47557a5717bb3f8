#pragma once
/// \file `highways compare DIR`: paired per-seed comparison of two lines of a finished sweep.
#include <CLI/CLI.hpp>

namespace hw {

/// Registers the `compare` subcommand; its callback sets `exit_code`.
void add_compare_command(CLI::App& app, int& exit_code);

}  // namespace hw
