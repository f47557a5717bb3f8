#pragma once
/// \file Cells covered by a vehicle's footprint (axis-aligned bounds of the rotated rectangle).
#include <cmath>
#include <vector>

#include "src/core/grid.hpp"
#include "src/core/limits.hpp"

namespace hw {

/// Inclusive range of unwrapped cell coordinates overlapped by a footprint.
struct CellBox {
  int i0, i1;  ///< columns, cells (may fall outside [0, L) before wrapping)
  int j0, j1;  ///< rows, cells
};

/// Touching a cell edge within this is not overlapping the cell, cells.
inline constexpr double kFootprintSlack = 1e-7;

/// Half-extents (hx, hy) of the axis-aligned bounds of the footprint at heading theta, cells.
inline void footprint_half_extents(const Footprint& fp, double theta, double& hx, double& hy) {
  // The two resting headings are by far the most common: skip the trigonometry for them (same values).
  double c, s;
  if (theta == 0.0) {
    c = 1.0;
    s = 0.0;
  } else if (theta == 1.5707963267948966) {
    c = 6.123233995736766e-17;  // |cos(pi/2)| in double precision
    s = 1.0;
  } else {
    c = std::abs(std::cos(theta));
    s = std::abs(std::sin(theta));
  }
  hx = 0.5 * fp.length * c + 0.5 * fp.width * s;
  hy = 0.5 * fp.length * s + 0.5 * fp.width * c;
}

/// Cell range the footprint at (x, y, theta) overlaps; touching an edge (within kFootprintSlack) is not overlapping.
inline CellBox footprint_box(const Footprint& fp, double x, double y, double theta) {
  constexpr double kSlack = kFootprintSlack;
  double hx, hy;
  footprint_half_extents(fp, theta, hx, hy);
  return {floor_int(x - hx + kSlack), floor_int(x + hx - kSlack), floor_int(y - hy + kSlack),
          floor_int(y + hy - kSlack)};
}

/// Dense index of unwrapped cell (i, j): wrapped on a torus; -1 if off a bounded grid.
inline int box_cell_index(const Grid& grid, int i, int j) {
  if (grid.wrap()) {
    const int n = grid.size();
    if (i < 0) i += n; else if (i >= n) i -= n;
    if (j < 0) j += n; else if (j >= n) j -= n;
    if (i < 0 || i >= n || j < 0 || j >= n) {
      const Cell c = grid.offset({i, j}, 0, 0);
      i = c.i;
      j = c.j;
    }
    return grid.index({i, j});
  }
  if (!grid.inside({i, j})) return -1;
  return grid.index({i, j});
}

/// Up to four cells (dense indices) that the footprint at (x, y, theta) overlaps; `out` is cleared first.
/// Cells off a bounded grid appear as -1 (never reserved).
void footprint_cells(const Grid& grid, const Footprint& fp, double x, double y, double theta, std::vector<int>& out);

}  // namespace hw
