#pragma once
/// \file Square grid of unit cells, wrap-around (torus) or bounded, with wrap-aware geometry.
#include <cmath>
#include <cstdint>
#include <vector>

namespace hw {

/// floor(v) as an int, exact for |v| < 2^31; much cheaper than std::floor on x86-64 without SSE4.1.
inline int floor_int(double v) {
  const int i = static_cast<int>(v);
  return i - (v < static_cast<double>(i) ? 1 : 0);
}

/// Integer cell coordinates (i = column along x, j = row along y), in cells.
struct Cell {
  int i = 0;  ///< column index, cells
  int j = 0;  ///< row index, cells
  /// Equality of both coordinates.
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// Cardinal direction of travel on the grid.
enum class Dir : std::uint8_t { N, S, E, W };

/// Unit step (di, dj) of a direction: N = +y, S = -y, E = +x, W = -x.
constexpr Cell dir_step(Dir d) {
  switch (d) {
    case Dir::N: return {0, 1};
    case Dir::S: return {0, -1};
    case Dir::E: return {1, 0};
    case Dir::W: return {-1, 0};
  }
  return {0, 0};
}

/// The opposite direction.
constexpr Dir opposite(Dir d) {
  switch (d) {
    case Dir::N: return Dir::S;
    case Dir::S: return Dir::N;
    case Dir::E: return Dir::W;
    case Dir::W: return Dir::E;
  }
  return d;
}

/// True for E and W (travel along x).
constexpr bool is_horizontal(Dir d) { return d == Dir::E || d == Dir::W; }

/// Wraps an integer coordinate into [0, n); cheap for the usual case of at most one period off.
inline int wrap_int(int v, int n) {
  if (v >= 0 && v < n) return v;
  if (v < 0 && v >= -n) return v + n;
  if (v >= n && v < 2 * n) return v - n;
  return ((v % n) + n) % n;
}

/// Immutable L x L grid (or W x H when bounded); cell (i, j) has centre (i + 1/2, j + 1/2).
class Grid {
 public:
  /// A grid of side `size` cells; `wrap` makes it a torus; `blocked` (size*size, row-major j*size+i) marks obstacles.
  explicit Grid(int size = 1, bool wrap = true, std::vector<std::uint8_t> blocked = {});
  /// A bounded (or, if square, optionally wrapping) grid of `width` x `height` cells; `blocked` is row-major
  /// j*width+i. A torus must be square (throws std::invalid_argument otherwise).
  Grid(int width, int height, bool wrap, std::vector<std::uint8_t> blocked);

  /// Side length L, cells (the width on a rectangular bounded grid: use width()/height() there).
  int size() const { return size_; }
  /// Number of columns (cells along x).
  int width() const { return size_; }
  /// Number of rows (cells along y).
  int height() const { return height_; }
  /// Number of cells M = width * height (L^2 on a square grid).
  int cells() const { return size_ * height_; }
  /// True on a torus.
  bool wrap() const { return wrap_; }
  /// Dense index of a cell, j * width + i (cell must be inside).
  int index(Cell c) const { return c.j * size_ + c.i; }
  /// Cell of a dense index.
  Cell cell(int index) const { return {index % size_, index / size_}; }
  /// True if the cell is on the grid (before wrapping).
  bool inside(Cell c) const { return c.i >= 0 && c.j >= 0 && c.i < size_ && c.j < height_; }
  /// True if the cell is an obstacle.
  bool blocked(Cell c) const { return !blocked_.empty() && blocked_[index(c)] != 0; }
  /// True if any cell is an obstacle.
  bool has_obstacles() const { return has_obstacles_; }
  /// Number of cells that are not obstacles.
  int free_cells() const { return free_cells_; }
  /// Identity of the grid's contents: unique per constructed grid, shared by its copies (caches key on it).
  std::uint64_t id() const { return id_; }
  /// Neighbour one step in direction d; false if it falls off a bounded grid or is blocked.
  bool neighbor(Cell c, Dir d, Cell& out) const;
  /// Cell reached by adding (di, dj), wrapped on a torus (unchecked on bounded grids).
  Cell offset(Cell c, int di, int dj) const;
  /// Shortest signed difference b - a along one axis, cells (wrap-aware).
  double delta(double a, double b) const;
  /// Shortest signed integer difference b - a along one axis, cells (wrap-aware).
  int idelta(int a, int b) const;
  /// Distance still to go from `pos` to `target` travelling in direction `sign` (+1 or -1) along one axis, cells;
  /// on a torus taken in [-0.5, L - 0.5) so a small overshoot reads negative and a long leg stays long.
  double ahead(double pos, double target, int sign) const;
  /// Wrap a coordinate into [0, L), cells.
  double wrap_coord(double x) const;
  /// Cell containing a continuous point (wrapped), cells.
  Cell cell_at(double x, double y) const;
  /// Wrap-aware Manhattan distance, cells.
  int manhattan(Cell a, Cell b) const;

 private:
  int size_;  // width, cells
  int height_ = 1;
  bool wrap_;
  std::vector<std::uint8_t> blocked_;
  bool has_obstacles_ = false;
  int free_cells_ = 1;
  std::uint64_t id_ = 0;
};

// The geometry called per vehicle and physics step is defined here, inline (it was 8 % of an ideal run's
// instructions as out-of-line calls).

inline Cell Grid::offset(Cell c, int di, int dj) const {
  Cell n{c.i + di, c.j + dj};
  if (wrap_) {
    n.i = wrap_int(n.i, size_);
    n.j = wrap_int(n.j, size_);
  }
  return n;
}

inline double Grid::delta(double a, double b) const {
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

inline double Grid::ahead(double pos, double target, int sign) const {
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

inline double Grid::wrap_coord(double x) const {
  if (!wrap_) return x;
  const double l = size_;
  if (x >= 0.0 && x < l) return x;
  double r = (x >= l || x <= -l) ? std::fmod(x, l) : x;
  if (r < 0) r += l;
  if (r >= l) r -= l;
  return r;
}

inline Cell Grid::cell_at(double x, double y) const {
  int i = floor_int(wrap_coord(x));
  int j = floor_int(wrap_coord(y));
  if (wrap_) {
    i = wrap_int(i, size_);
    j = wrap_int(j, size_);
  }
  return {i, j};
}

}  // namespace hw
