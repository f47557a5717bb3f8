#include "src/core/map_generator.hpp"

#include <string>

namespace hw {

int warehouse_width(const WarehouseParams& p) {
  return 2 * (3 * p.home_pairs + 1) + p.blocks * p.block_length + p.blocks - 1;
}

int warehouse_height(const WarehouseParams& p) { return 4 * p.shelf_rows + 1; }

MapData generate_warehouse(const WarehouseParams& p) {
  MapData m;
  m.width = warehouse_width(p);
  m.height = warehouse_height(p);
  m.blocked.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  // One side: ".rr.rr." for two pairs.
  std::string side = ".";
  for (int k = 0; k < p.home_pairs; ++k) side += "rr.";
  for (int j = 0; j < m.height; ++j) {
    const int in_group = j % 4;  // 0: aisle, 1: endpoints, 2: shelves, 3: endpoints
    if (in_group == 0) continue;
    std::string row = side;
    for (int b = 0; b < p.blocks; ++b) {
      if (b > 0) row += '.';
      row += std::string(p.block_length, in_group == 2 ? '@' : 'e');
    }
    row += side;
    for (int i = 0; i < m.width; ++i) {
      const int idx = j * m.width + i;
      if (row[i] == '@') m.blocked[idx] = 1;
      if (row[i] == 'e') m.endpoints.push_back(idx);
      if (row[i] == 'r') m.homes.push_back(idx);
    }
  }
  return m;
}

}  // namespace hw
