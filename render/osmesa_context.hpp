#pragma once
/// \file An off-screen OpenGL context (OSMesa, llvmpipe) rendering into a buffer in memory.
#include <cstdint>
#include <memory>
#include <vector>

namespace hw {

/// A compatibility-profile OSMesa context with its own RGBA colour buffer (top row first).
class OsmesaContext {
 public:
  /// A context of width x height pixels; throws std::runtime_error if OSMesa cannot create one.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Makes this context current on the calling thread, rendering into `target` (width*height*4 bytes, top row
  /// first; valid after glFinish) or, when null, into the context's own buffer.
  void make_current(std::uint8_t* target = nullptr);
  /// The context's own colour buffer (used when make_current() was given no target).
  const std::vector<std::uint8_t>& pixels() const { return buffer_; }
  /// Width, pixels.
  int width() const { return width_; }
  /// Height, pixels.
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::uint8_t> buffer_;
  int width_;
  int height_;
  std::uint8_t* bound_ = nullptr;
};

}  // namespace hw
