#include "planning/passage_rule.hpp"

#include <cmath>

namespace hw {
namespace {

// Is `c` a passage cell along the vertical axis (vertical = true) or the horizontal one?
bool passage_along(const Grid& grid, Cell c, bool vertical) {
  if (grid.blocked(c)) return false;
  Cell n;
  const bool fn = grid.neighbor(c, Dir::N, n), fs = grid.neighbor(c, Dir::S, n);
  const bool fe = grid.neighbor(c, Dir::E, n), fw = grid.neighbor(c, Dir::W, n);
  return vertical ? (fn && fs && !fe && !fw) : (fe && fw && !fn && !fs);
}

Decision move_of(Dir d) { return static_cast<Decision>(static_cast<int>(d)); }

}  // namespace

PassageMap::PassageMap(const Grid& grid) : run_of_(static_cast<std::size_t>(grid.cells()), -1), grid_id_(grid.id()) {
  first_.push_back(0);
  if (grid.wrap()) return;
  for (int vertical = 0; vertical < 2; ++vertical) {
    const Dir back = vertical ? Dir::S : Dir::W, ahead = vertical ? Dir::N : Dir::E;
    for (int k = 0; k < grid.cells(); ++k) {
      const Cell c = grid.cell(k);
      if (run_of_[static_cast<std::size_t>(k)] >= 0 || !passage_along(grid, c, vertical != 0)) continue;
      Cell prev;
      if (grid.neighbor(c, back, prev) && passage_along(grid, prev, vertical != 0)) continue;  // not the run's start
      const int r = runs();
      for (Cell x = c;;) {
        run_of_[static_cast<std::size_t>(grid.index(x))] = r;
        cells_.push_back(grid.index(x));
        Cell next;
        if (!grid.neighbor(x, ahead, next) || !passage_along(grid, next, vertical != 0)) break;
        x = next;
      }
      first_.push_back(cells_.size());
    }
  }
}

bool passage_conflict(const Hub& hub, const PassageMap& passages, const Limits& lim, double window, double horizon,
                      int self, double now, const StepQuery& q) {
  if (!is_move(q.d) || q.t0 > horizon) return false;
  const int r = passages.run(q.to);
  if (r < 0 || passages.run(q.from) == r) return false;
  const std::span<const int> run = passages.cells(r);
  const Grid& grid = hub.grid();
  const Dir dir = move_dir(q.d);
  const Decision against = move_of(opposite(dir));
  const double t_move = 1.0 / lim.v_max;
  const double lo = now + q.t0 - t_move;
  const double hi = now + q.t0 + static_cast<double>(run.size()) * t_move + window;
  auto used_against = [&](int cell) {
    for (const StayInterval& s : hub.index().stays(cell)) {
      if (s.vehicle == self || s.d != against) continue;
      if (s.t_out >= lo && s.t_in <= hi) return true;
    }
    return false;
  };
  for (int cell : run)
    if (used_against(cell)) return true;
  // The cell beyond the far end: a vehicle there about to move in.
  Cell far;
  const int last = dir == Dir::N || dir == Dir::E ? run.back() : run.front();
  return grid.neighbor(grid.cell(last), dir, far) && used_against(grid.index(far));
}

}  // namespace hw
