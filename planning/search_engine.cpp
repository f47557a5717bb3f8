#include "planning/search_engine.hpp"

#include <cstdlib>

#include "planning/distance_table.hpp"

namespace hw {

double grid_heuristic(const Grid& grid, const Limits& lim, DiscreteState s, Cell goal) {
  if (grid.has_obstacles()) return exact_heuristic(grid, lim, s, goal);  // bounded maps: BFS distance table
  const int dx = std::abs(grid.idelta(s.cell.i, goal.i));
  const int dy = std::abs(grid.idelta(s.cell.j, goal.j));
  const bool turn = (dx != 0 && dy != 0) || (dx != 0 && s.r == Orient::V) || (dy != 0 && s.r == Orient::H);
  return (dx + dy) / lim.v_max + (turn ? turn_time(lim) : 0.0);
}

void SearchEngine::prepare(std::size_t states) {
  if (g_.size() < states) {
    g_.resize(states);
    t_.resize(states);
    parent_.resize(states);
    dec_.resize(states);
    stamp_.assign(states, 0);
    gen_ = 0;
  }
  ++gen_;
  if (gen_ >= 0x7fffffffu) {  // stamps 2*gen and 2*gen+1 must not wrap
    std::fill(stamp_.begin(), stamp_.end(), 0);
    gen_ = 1;
  }
}

double SearchEngine::heuristic(const Grid& grid, int cell, int r, int m, Cell goal) const {
  const Cell c = grid.cell(cell);
  const int dx = std::abs(grid.idelta(c.i, goal.i));
  const int dy = std::abs(grid.idelta(c.j, goal.j));
  if (dx == 0 && dy == 0) return 0.0;  // at the goal (its final stop is already in g)
  const bool horiz = r == static_cast<int>(Orient::H);
  const bool turn = (dx != 0 && dy != 0) || (dx != 0 && !horiz) || (dy != 0 && horiz);
  // Maps with obstacles: exact (breadth-first) distance instead of Manhattan; +inf when unreachable.
  const double cells_to_go = grid.has_obstacles() ? map_distance(grid, c, goal) : dx + dy;
  double h = cells_to_go * t_move_ + (turn ? t_turn_ : 0.0);
  if (timed_) {
    // Every leg pays an acceleration and a deceleration; a leg under way has paid its acceleration.
    const int legs = (dx != 0) + (dy != 0);
    const bool along = m != 0 && ((horiz && dx != 0) || (!horiz && dy != 0));
    if (along) h += acc_ + 2.0 * acc_ * (legs - 1);
    else h += (m != 0 ? acc_ : 0.0) + 2.0 * acc_ * legs;
  }
  return h;
}

}  // namespace hw
