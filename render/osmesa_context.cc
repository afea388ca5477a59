#include "render/osmesa_context.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cobuild::render {

struct OffscreenContext::Impl {
  OSMesaContext context{nullptr};
  int width{0}, height{0};
  RenderTarget target{RenderTarget::kFramebufferObject};
  // OSMesa's client buffer, bottom row first: the frame itself for
  // kOsmesaBuffer, a 1x1 placeholder that makes the context current otherwise
  std::vector<std::uint8_t> buffer;
  GLuint framebuffer{0}, color{0}, depth{0};
};

OffscreenContext::OffscreenContext(int width, int height, RenderTarget target) : impl_(std::make_unique<Impl>()) {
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
  impl_->target = target;
  const bool fbo = target == RenderTarget::kFramebufferObject;
  impl_->buffer.assign(fbo ? 4 : static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, fbo ? 1 : width, fbo ? 1 : height)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  if (fbo) {
    glGenFramebuffers(1, &impl_->framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, impl_->framebuffer);
    glGenRenderbuffers(1, &impl_->color);
    glBindRenderbuffer(GL_RENDERBUFFER, impl_->color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, impl_->color);
    glGenRenderbuffers(1, &impl_->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, impl_->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, impl_->depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      OSMesaDestroyContext(impl_->context);
      throw std::runtime_error("the framebuffer object is incomplete (status " + std::to_string(status) + ")");
    }
  }
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context == nullptr) return;
  if (impl_->framebuffer != 0) {
    MakeCurrent();
    glDeleteFramebuffers(1, &impl_->framebuffer);
    glDeleteRenderbuffers(1, &impl_->color);
    glDeleteRenderbuffers(1, &impl_->depth);
  }
  OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::MakeCurrent() {
  const bool fbo = impl_->target == RenderTarget::kFramebufferObject;
  if (OSMesaGetCurrentContext() != impl_->context) {
    OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, fbo ? 1 : impl_->width,
                      fbo ? 1 : impl_->height);
  }
  if (fbo) glBindFramebuffer(GL_FRAMEBUFFER, impl_->framebuffer);
}

int OffscreenContext::width() const { return impl_->width; }
int OffscreenContext::height() const { return impl_->height; }
RenderTarget OffscreenContext::target() const { return impl_->target; }

std::string OffscreenContext::Description() const {
  auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s != nullptr ? s : "?");
  };
  return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION) +
         (impl_->target == RenderTarget::kFramebufferObject ? ", framebuffer object" : ", OSMesa buffer");
}

Image OffscreenContext::ReadPixels() const {
  Image image;
  image.width = impl_->width;
  image.height = impl_->height;
  const std::size_t row = static_cast<std::size_t>(impl_->width) * 4;
  image.rgba.resize(row * impl_->height);
  if (impl_->target == RenderTarget::kOsmesaBuffer) {
    glFinish();
    for (int y = 0; y < impl_->height; ++y) {
      std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                  impl_->buffer.data() + static_cast<std::size_t>(impl_->height - 1 - y) * row, row);
    }
    return image;
  }
  // glReadPixels waits for the frame; then flip the rows in place
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, impl_->width, impl_->height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  for (int y = 0; y < impl_->height / 2; ++y) {
    std::uint8_t* top = image.rgba.data() + static_cast<std::size_t>(y) * row;
    std::swap_ranges(top, top + row, image.rgba.data() + static_cast<std::size_t>(impl_->height - 1 - y) * row);
  }
  return image;
}

}  // namespace cobuild::render
