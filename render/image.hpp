#pragma once
/// \file An RGBA picture in memory, top row first.
#include <cstdint>
#include <vector>

#include "render/scene_view.hpp"

namespace hw {

/// Width x height RGBA pixels, row-major, top row first.
struct Image {
  int width = 0;                    ///< pixels
  int height = 0;                   ///< pixels
  std::vector<std::uint8_t> rgba;   ///< 4 bytes per pixel
  /// Colour of pixel (x, y), y = 0 at the top.
  Rgba at(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

}  // namespace hw
