#pragma once
/// \file A warehouse floor: size, obstacle cells (shelves, walls), endpoint cells and home cells.
#include <cstdint>
#include <string>
#include <vector>

#include "src/core/grid.hpp"

namespace hw {

/// A bounded map as read from a file or generated: cells indexed j * width + i, row j = line j of the text.
struct MapData {
  int width = 0;                       ///< columns, cells
  int height = 0;                      ///< rows, cells
  std::vector<std::uint8_t> blocked;   ///< width*height flags: 1 = obstacle
  std::vector<int> endpoints;          ///< dense indices of endpoint cells ('e': task locations next to shelves)
  std::vector<int> homes;              ///< dense indices of home cells ('r': robot home stations)
};

/// The map as text, one line per row j = 0.. (top line first): '.' free, '@' obstacle, 'e' endpoint, 'r' home.
std::string map_to_text(const MapData& map);

/// Connected components of the free cells of a grid (4-neighbourhood via Grid::neighbor, wrap-aware);
/// -1 for obstacles. Rotation is possible in every cell, so a cell is reachable iff it shares the component.
std::vector<int> free_components(const Grid& grid);

}  // namespace hw
