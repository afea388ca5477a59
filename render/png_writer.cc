#include <png.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "render/image.h"

namespace cobuild::render {
namespace {

struct PngWrite {
  png_structp png{nullptr};
  png_infop info{nullptr};
  ~PngWrite() { png_destroy_write_struct(&png, &info); }
};

struct PngRead {
  png_structp png{nullptr};
  png_infop info{nullptr};
  ~PngRead() { png_destroy_read_struct(&png, &info, nullptr); }
};

bool WriteTo(std::FILE* file, const Image& image, int compression) {
  PngWrite w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (w.png == nullptr) return false;
  w.info = png_create_info_struct(w.png);
  if (w.info == nullptr) return false;
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_init_io(w.png, file);
  png_set_compression_level(w.png, compression);
  // frames are photographs of shaded geometry: the Sub filter alone is much
  // faster than adaptive filtering and nearly as small
  png_set_filter(w.png, 0, compression <= 3 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(w.png, w.info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(w.png, const_cast<png_bytep>(image.at(0, y)));
  }
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

bool WritePng(const std::string& path, const Image& image, int compression, std::string* error) {
  namespace fs = std::filesystem;
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    if (error) *error = "invalid image size";
    return false;
  }
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) {
    if (error) *error = "cannot create '" + tmp.string() + "': " + std::strerror(errno);
    return false;
  }
  const bool written = WriteTo(file, image, compression);
  const bool closed = std::fclose(file) == 0;
  std::error_code ec;
  if (!written || !closed) {
    if (error) *error = "cannot write PNG '" + path + "'";
    fs::remove(tmp, ec);
    return false;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    if (error) *error = "cannot rename onto '" + path + "': " + ec.message();
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

bool ReadPng(const std::string& path, Image* image, std::string* error) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    if (error) *error = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  PngRead r;
  bool ok = false;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (r.png != nullptr) r.info = png_create_info_struct(r.png);
  if (r.info != nullptr && !setjmp(png_jmpbuf(r.png))) {
    png_init_io(r.png, file);
    png_read_info(r.png, r.info);
    png_set_expand(r.png);
    png_set_strip_16(r.png);
    png_set_gray_to_rgb(r.png);
    png_set_add_alpha(r.png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(r.png, r.info);
    image->width = static_cast<int>(png_get_image_width(r.png, r.info));
    image->height = static_cast<int>(png_get_image_height(r.png, r.info));
    image->rgba.assign(static_cast<std::size_t>(image->width) * image->height * 4, 0);
    for (int y = 0; y < image->height; ++y) {
      png_read_row(r.png, image->rgba.data() + static_cast<std::size_t>(y) * image->width * 4, nullptr);
    }
    ok = true;
  }
  std::fclose(file);
  if (!ok && error) *error = "cannot decode PNG '" + path + "'";
  return ok;
}

}  // namespace cobuild::render
