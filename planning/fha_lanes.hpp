#pragma once
/// \file The one-way lanes of the fixed highways (FHA): direction by the parity of the row or column.
#include "src/core/discrete.hpp"
#include "src/core/grid.hpp"

namespace hw {

/// True if a move d out of cell `from` (dense index) follows its lane: rows with even j run E, odd j run W;
/// columns with even i run N, odd i run S. On a bounded grid the outermost rows and columns run both ways
/// (a ring road, so every cell stays reachable). Rot and Wait are always allowed.
bool lane_allows(const Grid& grid, int from, Decision d);

}  // namespace hw
