#pragma once
/// \file Map import: MovingAI `.map` files and the RHCR Kiva text format; errors name FILE:LINE:COL.
#include <string>

#include "src/core/map_data.hpp"

namespace hw {

/// Largest accepted map side, cells.
inline constexpr int kMaxMapSide = 4096;

/// Parses a MovingAI map ("type octile", "height H", "width W", "map", then H rows of W characters:
/// '.', 'G', 'S' free; '@', 'O', 'T', 'W' blocked). `name` is used in InputError messages.
MapData parse_movingai_map(const std::string& text, const std::string& name);

/// Parses an RHCR Kiva map (line 1 "rows,cols"; lines 2-4 the endpoint, robot and max-time counts, read but not
/// enforced; then rows of '.' travel, '@' shelf, 'e' endpoint, 'r' robot home). Throws InputError.
MapData parse_kiva_map(const std::string& text, const std::string& name);

/// Reads a map file, picking the format from its first line ("type ..." = MovingAI, "R,C" = Kiva).
MapData load_map_file(const std::string& path);

}  // namespace hw
