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

namespace {

/// Wraps an integer coordinate into [0, n); cheap for the usual case of at most one period off.
inline int wrap_int(int v, int n) {
  if (v >= 0 && v < n) return v;
  if (v < 0 && v >= -n) return v + n;
  if (v >= n && v < 2 * n) return v - n;
  return ((v % n) + n) % n;
}

}  // namespace

Cell Grid::offset(Cell c, int di, int dj) const {
  Cell n{c.i + di, c.j + dj};
  if (wrap_) {
    n.i = wrap_int(n.i, size_);
    n.j = wrap_int(n.j, size_);
  }
  return n;
}

double Grid::delta(double a, double b) const {
  double d = b - a;
  if (wrap_) {
    const double l = size_;
    // Same result as fmod-then-fold, without the fmod for differences of less than one period.
    if (d > l || d < -l) d = std::fmod(d, l);
    if (d > 0.5 * l) d -= l;
    if (d < -0.5 * l) d += l;
  }
  return d;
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

double Grid::ahead(double pos, double target, int sign) const {
  double d = sign * (target - pos);
  if (wrap_) {
    const double l = size_;
    d += 0.5;
    if (d >= l || d <= -l) d = std::fmod(d, l);
    if (d < 0) d += l;
    d -= 0.5;
  }
  return d;
}

double Grid::wrap_coord(double x) const {
  if (!wrap_) return x;
  const double l = size_;
  if (x >= 0.0 && x < l) return x;
  double r = (x >= l || x <= -l) ? std::fmod(x, l) : x;
  if (r < 0) r += l;
  if (r >= l) r -= l;
  return r;
}

Cell Grid::cell_at(double x, double y) const {
  int i = floor_int(wrap_coord(x));
  int j = floor_int(wrap_coord(y));
  if (wrap_) {
    i = wrap_int(i, size_);
    j = wrap_int(j, size_);
  }
  return {i, j};
}

int Grid::manhattan(Cell a, Cell b) const {
  return std::abs(idelta(a.i, b.i)) + std::abs(idelta(a.j, b.j));
}

}  // namespace hw
