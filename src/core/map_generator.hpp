#pragma once
/// \file Kiva-style warehouse layout generator: rows of shelf blocks with endpoints on both long sides,
/// one-cell aisles, and home-station columns on both sides. The defaults give the classic 33 x 46 layout.
#include "src/core/map_data.hpp"

namespace hw {

/// Parameters of the generated layout (defaults: the classic 33 x 46 Kiva floor).
struct WarehouseParams {
  int shelf_rows = 8;     ///< groups of (endpoint row, shelf row, endpoint row), separated by one-row aisles
  int blocks = 3;         ///< shelf blocks per row, separated by one open column
  int block_length = 10;  ///< cells per shelf block
  int home_pairs = 2;     ///< pairs of home columns on each side, each pair flanked by open columns (".rr.rr.")
};

/// Width of the layout, cells: 2 (3 home_pairs + 1) + blocks * block_length + blocks - 1.
int warehouse_width(const WarehouseParams& p);
/// Height of the layout, cells: 4 shelf_rows + 1.
int warehouse_height(const WarehouseParams& p);

/// Generates the layout: rows 0, 4, 8, ... are open aisles; each group of three rows between them reads
/// endpoints / shelves / endpoints across the blocks, with home cells 'r' in the side columns of all three rows.
MapData generate_warehouse(const WarehouseParams& p);

}  // namespace hw
