// SPDX-License-Identifier: MIT
#include "render/frame_png.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gs::render {
namespace {

void on_error(png_structp png, png_const_charp msg) {
  auto* buf = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(buf, 256, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Only plain data lives in this frame, so the longjmp out of libpng skips no destructor.
bool encode(std::FILE* f, const Image& img, int level, char* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, on_error, on_warning);
  if (png == nullptr) {
    std::snprintf(err, 256, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               img.channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y) png_write_row(png, img.row(y));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_frame_png(const std::string& path, const Image& image, int zlib_level) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 3 && image.channels != 4) ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels) {
    throw Error(path + ": cannot write an empty or inconsistent image");
  }
  if (zlib_level < 0 || zlib_level > 9) throw Error(path + ": zlib level must be 0..9");
  AtomicFile out(path);
  char err[256] = {};
  if (!encode(out.stream(), image, zlib_level, err)) throw Error(path + ": PNG encoding failed: " + err);
  out.commit();
}

}  // namespace gs::render
