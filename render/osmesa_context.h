#pragma once

#include <memory>
#include <string>

#include "render/image.h"

namespace cobuild::render {

/// An off-screen OpenGL context with no display (OSMesa on llvmpipe): the GL
/// backend of the renderer. Kept behind this small interface so that an EGL
/// backend can replace it (Mesa removed OSMesa in 25.1).
class OffscreenContext {
 public:
  /// Creates a context and a width x height RGBA color buffer with a depth
  /// buffer, and makes it current. Throws std::runtime_error when OSMesa
  /// cannot create it.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const;
  int height() const;
  /// The GL_RENDERER and GL_VERSION strings.
  std::string Description() const;
  /// Waits for GL and copies the color buffer, top row first (GL is Y-up).
  Image ReadPixels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cobuild::render
