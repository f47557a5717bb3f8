#include "src/core/footprint.hpp"

#include <algorithm>

namespace hw {

void footprint_cells(const Grid& grid, const Footprint& fp, double x, double y, double theta, std::vector<int>& out) {
  out.clear();
  const CellBox b = footprint_box(fp, x, y, theta);
  for (int j = b.j0; j <= b.j1; ++j) {
    for (int i = b.i0; i <= b.i1; ++i) {
      const int idx = box_cell_index(grid, i, j);
      if (idx < 0) {
        out.push_back(-1);
      } else if (std::find(out.begin(), out.end(), idx) == out.end()) {
        out.push_back(idx);  // on tiny tori two unwrapped cells can be the same cell
      }
    }
  }
}

}  // namespace hw
