#include "planning/fha_lanes.hpp"

namespace hw {

bool lane_allows(const Grid& grid, int from, Decision d) {
  if (!is_move(d)) return true;
  const Cell c = grid.cell(from);
  const int last = grid.size() - 1;
  if (d == Decision::E || d == Decision::W) {
    if (!grid.wrap() && (c.j == 0 || c.j == last)) return true;
    return (d == Decision::E) == (c.j % 2 == 0);
  }
  if (!grid.wrap() && (c.i == 0 || c.i == last)) return true;
  return (d == Decision::N) == (c.i % 2 == 0);
}

}  // namespace hw
