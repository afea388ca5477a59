#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cobuild::render {

/// An RGBA8 image, rows top to bottom.
struct Image {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  /// The pixel at column x, row y (0 = top) as {r, g, b, a}.
  const std::uint8_t* at(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

/// Writes `image` as a PNG file, whole or not at all (temporary file, then
/// rename). `compression` is zlib's level 0..9; 1 is fast and small enough for
/// frame dumps. Returns false and sets `error` on failure.
bool WritePng(const std::string& path, const Image& image, int compression, std::string* error);

/// Reads a PNG file into RGBA8. Returns false and sets `error` on failure.
bool ReadPng(const std::string& path, Image* image, std::string* error);

}  // namespace cobuild::render
