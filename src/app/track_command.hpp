#pragma once
/// \file `highways track`: drive one vehicle through fixed maneuvers on the ideal and the Box2D backends and
/// report how closely the rigid body follows the ideal profile (text table, JSON, gnuplot PNGs).
#include <CLI/CLI.hpp>

namespace hw {

/// Registers the `track` subcommand on the app; the callback sets `exit_code`.
void add_track_command(CLI::App& app, int& exit_code);

}  // namespace hw
