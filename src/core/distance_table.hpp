#pragma once
/// \file Exact distances on maps with obstacles: a cached breadth-first distance table per target cell, shared
/// by the planners (their admissible heuristic on such maps instead of the Manhattan distance).
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "src/core/discrete.hpp"
#include "src/core/grid.hpp"
#include "src/core/limits.hpp"

namespace hw {

/// Breadth-first distances (cells, 4-neighbourhood through Grid::neighbor) to target cells, computed on first use.
class DistanceTable {
 public:
  /// Distance value of a cell that cannot reach the target.
  static constexpr std::int32_t kUnreachable = -1;

  /// An empty cache for `grid` (copied; tables are built lazily).
  explicit DistanceTable(const Grid& grid);
  /// The grid the distances are measured on.
  const Grid& grid() const { return grid_; }
  /// Distances from every cell (dense index) to `goal`, cells; kUnreachable where no path exists.
  const std::vector<std::int32_t>& to(Cell goal);
  /// Distance from `from` to `goal`, cells (kUnreachable if none).
  std::int32_t distance(Cell from, Cell goal) { return to(goal)[grid_.index(from)]; }
  /// Number of target tables currently cached.
  std::size_t tables() const { return tables_.size(); }
  /// Breadth-first searches run so far (cache misses).
  long builds() const { return builds_; }

 private:
  Grid grid_;
  std::unordered_map<int, std::vector<std::int32_t>> tables_;
  std::size_t cached_entries_ = 0;
  int last_goal_ = -1;
  const std::vector<std::int32_t>* last_ = nullptr;
  long builds_ = 0;
  std::vector<int> queue_;
};

/// The per-thread table of `grid` (replaced when a grid with another id() is seen).
DistanceTable& distance_table_for(const Grid& grid);

/// Exact distance from `from` to `goal` on `grid` through the per-thread table, cells; +infinity if unreachable.
double map_distance(const Grid& grid, Cell from, Cell goal);

/// Admissible heuristic with exact distances: BFS distance / v-bar, plus one turn when the route needs one, s;
/// +infinity when the goal cannot be reached.
double exact_heuristic(const Grid& grid, const Limits& lim, DiscreteState s, Cell goal);

}  // namespace hw
