#include "src/core/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace hw {

void footprint_cells(const Grid& grid, const Footprint& fp, double x, double y, double theta, std::vector<int>& out) {
  out.clear();
  constexpr double kSlack = 1e-7;  // touching a cell edge is not overlapping it, cells
  const double c = std::abs(std::cos(theta));
  const double s = std::abs(std::sin(theta));
  const double hx = 0.5 * fp.length * c + 0.5 * fp.width * s;
  const double hy = 0.5 * fp.length * s + 0.5 * fp.width * c;
  const int i0 = static_cast<int>(std::floor(x - hx + kSlack));
  const int i1 = static_cast<int>(std::floor(x + hx - kSlack));
  const int j0 = static_cast<int>(std::floor(y - hy + kSlack));
  const int j1 = static_cast<int>(std::floor(y + hy - kSlack));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      Cell cell{i, j};
      if (grid.wrap()) {
        cell = grid.offset(cell, 0, 0);
      } else if (!grid.inside(cell)) {
        out.push_back(-1);  // outside a bounded grid: never reserved
        continue;
      }
      const int idx = grid.index(cell);
      if (std::find(out.begin(), out.end(), idx) == out.end()) out.push_back(idx);
    }
  }
}

}  // namespace hw
