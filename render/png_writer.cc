#include <png.h>

#include <cstdio>
#include <cstring>

#include "models/atomic_file.h"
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

// Whether every pixel of `image` has alpha 255.
bool Opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    if (image.rgba[i] != 255) return false;
  }
  return true;
}

// Encodes `image` as PNG into `out`.
bool Encode(const Image& image, int compression, std::string& out) {
  PngWrite w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (w.png == nullptr) return false;
  w.info = png_create_info_struct(w.png);
  if (w.info == nullptr) return false;
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_set_write_fn(
      w.png, &out,
      [](png_structp png, png_bytep data, png_size_t length) {
        static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
      },
      nullptr);
  png_set_compression_level(w.png, compression);
  // frames are photographs of shaded geometry: the Sub filter alone is much
  // faster than adaptive filtering and nearly as small
  png_set_filter(w.png, 0, compression <= 3 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  const bool opaque = Opaque(image);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(w.png, w.info);
  if (opaque) png_set_filler(w.png, 0, PNG_FILLER_AFTER);  // rows stay RGBA in memory; the filler byte is not written
  for (int y = 0; y < image.height; ++y) png_write_row(w.png, const_cast<png_bytep>(image.at(0, y)));
  png_write_end(w.png, nullptr);
  return true;
}

// Decodes the PNG `file` into `image` as RGBA. libpng reports an error by
// a longjmp back to the setjmp here: nothing in this frame is changed after
// it (so nothing can be clobbered) and nothing in it has a destructor.
bool Decode(png_structp png, png_infop info, std::FILE* file, Image* image) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image->width = static_cast<int>(png_get_image_width(png, info));
  image->height = static_cast<int>(png_get_image_height(png, info));
  image->rgba.assign(static_cast<std::size_t>(image->width) * image->height * 4, 0);
  for (int y = 0; y < image->height; ++y) {
    png_read_row(png, image->rgba.data() + static_cast<std::size_t>(y) * image->width * 4, nullptr);
  }
  return true;
}

}  // namespace

bool WritePng(const std::string& path, const Image& image, int compression, std::string* error) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    if (error) *error = "invalid image size";
    return false;
  }
  std::string png;
  png.reserve(image.rgba.size() / 2);
  if (!Encode(image, compression, png)) {
    if (error) *error = "cannot encode PNG '" + path + "'";
    return false;
  }
  return models::WriteFileAtomically(path, png, error);
}

bool ReadPng(const std::string& path, Image* image, std::string* error) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    if (error) *error = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  PngRead r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (r.png != nullptr) r.info = png_create_info_struct(r.png);
  const bool ok = r.info != nullptr && Decode(r.png, r.info, file, image);
  std::fclose(file);
  if (!ok && error) *error = "cannot decode PNG '" + path + "'";
  return ok;
}

}  // namespace cobuild::render
