#pragma once
/// \file Cells covered by a vehicle's footprint (axis-aligned bounds of the rotated rectangle).
#include <vector>

#include "src/core/grid.hpp"
#include "src/core/limits.hpp"

namespace hw {

/// Up to four cells (dense indices) that the footprint at (x, y, theta) overlaps; `out` is cleared first.
void footprint_cells(const Grid& grid, const Footprint& fp, double x, double y, double theta, std::vector<int>& out);

}  // namespace hw
