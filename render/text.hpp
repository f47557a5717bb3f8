#pragma once
/// \file Bitmap text as rectangles (stb_easy_font), for the overlay.
#include <string>
#include <vector>

namespace hw {

/// One axis-aligned rectangle of a glyph, in font units (x right, y down; a line is about 12 units high).
struct GlyphQuad {
  float x0 = 0;  ///< left, font units
  float y0 = 0;  ///< top, font units
  float x1 = 0;  ///< right, font units
  float y1 = 0;  ///< bottom, font units
};

/// The rectangles that draw `text` with its top-left corner at (0, 0).
std::vector<GlyphQuad> text_quads(const std::string& text);
/// Width of `text`, font units.
float text_width(const std::string& text);
/// Height of one text line, font units.
inline constexpr float kTextLineHeight = 12.0f;

}  // namespace hw
