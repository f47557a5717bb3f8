#include "planning/search_engine.hpp"

#include <sys/mman.h>

#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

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
  if (st_size_ < states) {
    // A table of more than a huge page goes on huge pages: a search touches states scattered over all of it.
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    const std::size_t want = states * sizeof(State);
    const std::size_t align = want >= kHugePage ? kHugePage : 64;
    const std::size_t bytes = (want + align - 1) / align * align;
    st_.reset();
    st_size_ = 0;
    void* p = std::aligned_alloc(align, bytes);
    if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    if (align == kHugePage) madvise(p, bytes, MADV_HUGEPAGE);  // a hint only: ignored where unsupported
#endif
    State* table = static_cast<State*>(p);
    std::uninitialized_fill_n(table, states, State{0.0, 0.0f, -1, 0, 0});
    st_.reset(table);
    st_size_ = states;
    gen_ = 0;
  }
  ++gen_;
  if (gen_ >= 0x7fffffffu) {  // stamps 2*gen and 2*gen+1 must not wrap
    for (std::size_t k = 0; k < st_size_; ++k) st_[k].stamp = 0;
    gen_ = 1;
  }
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
