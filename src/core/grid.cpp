#include "src/core/grid.hpp"

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace hw {

Grid::Grid(int size, bool wrap, std::vector<std::uint8_t> blocked) : Grid(size, size, wrap, std::move(blocked)) {}

Grid::Grid(int width, int height, bool wrap, std::vector<std::uint8_t> blocked)
    : size_(width), height_(height), wrap_(wrap), blocked_(std::move(blocked)) {
  if (wrap_ && width != height) throw std::invalid_argument("a wrap-around grid must be square");
  if (!blocked_.empty() && blocked_.size() != static_cast<std::size_t>(width) * height) {
    throw std::invalid_argument("grid obstacle mask has the wrong size");
  }
  free_cells_ = cells();
  for (std::uint8_t b : blocked_) free_cells_ -= b != 0;
  has_obstacles_ = free_cells_ != cells();
  static std::atomic<std::uint64_t> next_id{1};
  id_ = next_id.fetch_add(1);
}

bool Grid::neighbor(Cell c, Dir d, Cell& out) const {
  const Cell s = dir_step(d);
  Cell n{c.i + s.i, c.j + s.j};
  if (wrap_) {
    n = offset(c, s.i, s.j);
  } else if (!inside(n)) {
    return false;
  }
  if (blocked(n)) return false;
  out = n;
  return true;
}

int Grid::idelta(int a, int b) const {
  int d = b - a;
  if (wrap_) {
    d %= size_;
    if (2 * d > size_) d -= size_;
    if (2 * d < -size_) d += size_;
  }
  return d;
}

int Grid::manhattan(Cell a, Cell b) const {
  return std::abs(idelta(a.i, b.i)) + std::abs(idelta(a.j, b.j));
}

}  // namespace hw
