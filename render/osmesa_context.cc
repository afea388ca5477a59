#include "render/osmesa_context.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace cobuild::render {

struct OffscreenContext::Impl {
  OSMesaContext context{nullptr};
  int width{0}, height{0};
  std::vector<std::uint8_t> buffer;  // what OSMesa renders into, bottom row first
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::runtime_error("render size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is out of range (1..16384)");
  }
  // an OpenGL 3.3 core profile (Mesa 22's llvmpipe offers up to 4.5)
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr) throw std::runtime_error("OSMesaCreateContextAttribs failed");
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

int OffscreenContext::width() const { return impl_->width; }
int OffscreenContext::height() const { return impl_->height; }

std::string OffscreenContext::Description() const {
  auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s != nullptr ? s : "?");
  };
  return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

Image OffscreenContext::ReadPixels() const {
  glFinish();
  Image image;
  image.width = impl_->width;
  image.height = impl_->height;
  image.rgba.resize(impl_->buffer.size());
  const std::size_t row = static_cast<std::size_t>(impl_->width) * 4;
  for (int y = 0; y < impl_->height; ++y) {
    std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                impl_->buffer.data() + static_cast<std::size_t>(impl_->height - 1 - y) * row, row);
  }
  return image;
}

}  // namespace cobuild::render
