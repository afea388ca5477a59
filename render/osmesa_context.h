#pragma once

#include <memory>
#include <string>

#include "render/image.h"

namespace cobuild::render {

/// Where the GL draws a frame.
enum class RenderTarget {
  kFramebufferObject,  ///< an FBO with RGBA8 and depth/stencil renderbuffers (the default)
  kOsmesaBuffer,       ///< OSMesa's own client buffer (kept to compare against in bench/)
};

/// An off-screen OpenGL context with no display (OSMesa on llvmpipe): the GL
/// backend of the renderer. Kept behind this small interface so that an EGL
/// backend can replace it (Mesa removed OSMesa in 25.1): an EGL backend makes
/// a surfaceless context and the same framebuffer object.
class OffscreenContext {
 public:
  /// Creates a context and a width x height RGBA color buffer with a depth
  /// buffer, and makes it current. Throws std::runtime_error when OSMesa
  /// cannot create it or the framebuffer object is incomplete.
  OffscreenContext(int width, int height, RenderTarget target = RenderTarget::kFramebufferObject);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context (and its target) current on the calling thread.
  void MakeCurrent();
  int width() const;
  int height() const;
  RenderTarget target() const;
  /// The GL_RENDERER and GL_VERSION strings.
  std::string Description() const;
  /// Waits for GL and copies the color buffer, top row first (GL is Y-up).
  Image ReadPixels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cobuild::render
