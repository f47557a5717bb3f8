#pragma once
/// \file `highways render`: video (MP4 or PNG frames) of a scenario and emergent-highway maps.
#include <CLI/CLI.hpp>

namespace hw {

/// Largest accepted --size, pixels.
inline constexpr int kMaxRenderSize = 4096;
/// Smallest accepted --size, pixels.
inline constexpr int kMinRenderSize = 64;

/// Registers the `render` subcommand on the app; the callback sets `exit_code`.
void add_render_command(CLI::App& app, int& exit_code);

}  // namespace hw
