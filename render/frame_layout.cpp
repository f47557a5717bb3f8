#include "render/frame_layout.hpp"

#include <algorithm>
#include <cmath>

namespace hw {

FrameLayout frame_layout(int width, int height, int grid_w, int grid_h) {
  FrameLayout l;
  l.width = width;
  l.height = height;
  l.grid_w = std::max(1, grid_w);
  l.grid_h = std::max(1, grid_h);
  l.band = std::round(height / 16.0);
  const double margin = std::max(2.0, std::round(height / 128.0));
  const double avail_w = std::max(1.0, width - 2.0 * margin), avail_h = std::max(1.0, height - l.band - 2.0 * margin);
  l.cell = std::min(avail_w / l.grid_w, avail_h / l.grid_h);
  l.x0 = std::round((width - l.cell * l.grid_w) / 2.0);
  l.y0 = std::round(l.band + margin + (avail_h - l.cell * l.grid_h) / 2.0);
  return l;
}

}  // namespace hw
