#include "render/text.hpp"

#include <algorithm>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace hw {

std::vector<GlyphQuad> text_quads(const std::string& text) {
  std::string copy = text;
  // stb_easy_font writes 4 vertices of 16 bytes per quad; a character needs at most about 10 quads.
  std::vector<char> buf(copy.size() * 64 * 10 + 64);
  unsigned char white[4] = {255, 255, 255, 255};
  const int quads = stb_easy_font_print(0, 0, copy.data(), white, buf.data(), static_cast<int>(buf.size()));
  std::vector<GlyphQuad> out;
  out.reserve(quads);
  for (int q = 0; q < quads; ++q) {
    GlyphQuad g{1e9f, 1e9f, -1e9f, -1e9f};
    for (int k = 0; k < 4; ++k) {
      const float* v = reinterpret_cast<const float*>(buf.data() + (q * 4 + k) * 16);
      g.x0 = std::min(g.x0, v[0]);
      g.y0 = std::min(g.y0, v[1]);
      g.x1 = std::max(g.x1, v[0]);
      g.y1 = std::max(g.y1, v[1]);
    }
    out.push_back(g);
  }
  return out;
}

float text_width(const std::string& text) {
  std::string copy = text;
  return static_cast<float>(stb_easy_font_width(copy.data()));
}

}  // namespace hw
