#include "render/osmesa_context.hpp"

#include "render/gl_api.hpp"

#include <stdexcept>
#include <string>

namespace hw {

struct OsmesaContext::Impl {
  OSMesaContext ctx = nullptr;
};

OsmesaContext::OsmesaContext(int width, int height)
    : impl_(std::make_unique<Impl>()), buffer_(static_cast<std::size_t>(width) * height * 4), width_(width),
      height_(height) {
  impl_->ctx = gl_api().CreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
  make_current();
}

OsmesaContext::~OsmesaContext() {
  if (impl_->ctx) gl_api().DestroyContext(impl_->ctx);
}

void OsmesaContext::make_current(std::uint8_t* target) {
  std::uint8_t* buf = target ? target : buffer_.data();
  if (gl_api().GetCurrentContext() == impl_->ctx && bound_ == buf) return;  // re-binding every frame is expensive
  bound_ = buf;
  if (!gl_api().MakeCurrent(impl_->ctx, buf, GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa: cannot make the context current (" + std::to_string(width_) + "x" +
                             std::to_string(height_) + ")");
  gl_api().PixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top row of the picture
}

}  // namespace hw
