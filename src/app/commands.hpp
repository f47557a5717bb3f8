#pragma once
/// \file Registers every subcommand of the `highways` executable.
#include <CLI/CLI.hpp>

namespace hw {

/// Adds all subcommands to `app`; their callbacks set `exit_code`.
void add_commands(CLI::App& app, int& exit_code);

}  // namespace hw
