#include "planning/search_engine.hpp"

#include <cstdlib>
#include <limits>

#include "src/core/distance_table.hpp"

namespace hw {

double grid_heuristic(const Grid& grid, const Limits& lim, DiscreteState s, Cell goal) {
  if (grid.has_obstacles()) return exact_heuristic(grid, lim, s, goal);  // bounded maps: BFS distance table
  const int dx = std::abs(grid.idelta(s.cell.i, goal.i));
  const int dy = std::abs(grid.idelta(s.cell.j, goal.j));
  const bool turn = (dx != 0 && dy != 0) || (dx != 0 && s.r == Orient::V) || (dy != 0 && s.r == Orient::H);
  return (dx + dy) / lim.v_max + (turn ? turn_time(lim) : 0.0);
}

void SearchEngine::prepare_grid(const Grid& grid) {
  if (grid_ready_ && grid_id_ == grid.id()) return;
  grid_ready_ = true;
  grid_id_ = grid.id();
  const int cells = grid.cells();
  coord_.resize(cells);
  nbr_.assign(static_cast<std::size_t>(cells) * 4, -1);
  for (int c = 0; c < cells; ++c) {
    const Cell here = grid.cell(c);
    coord_[c] = here;
    for (Dir d : {Dir::N, Dir::S, Dir::E, Dir::W}) {
      Cell n;
      if (grid.neighbor(here, d, n)) nbr_[c * 4 + static_cast<int>(d)] = grid.index(n);
    }
  }
  hx_.resize(grid.width());
  hy_.resize(grid.height());
}

void SearchEngine::prepare_goal(const Grid& grid, Cell goal) {
  for (int i = 0; i < grid.width(); ++i) hx_[i] = std::abs(grid.idelta(i, goal.i));
  for (int j = 0; j < grid.height(); ++j) hy_[j] = std::abs(grid.idelta(j, goal.j));
  dist_ = grid.has_obstacles() ? distance_table_for(grid).to(goal).data() : nullptr;
}

}  // namespace hw
