// SPDX-License-Identifier: MIT
// PNG input/output through libpng's full API.
//
// Error handling: libpng reports errors by calling an error callback that must not return. We
// longjmp out of it. To keep that well defined in C++, every setjmp sits in a small function
// ("stage") whose locals are all trivial and which allocates nothing: the C++ objects (pixel
// buffer, row pointers, the AtomicFile) live in the callers and are sized between stages, so a
// longjmp never skips a destructor. The error text is copied into a fixed char buffer.
//
// Reading uses libpng's transformations (palette -> RGB, grey -> RGB, tRNS -> alpha, 16 -> 8 bit
// by stripping the low byte, bit depths < 8 expanded), not the simplified png_image API, because
// the latter applies gamma correction and so would change the stored pixel values.
#include <png.h>
#include <sys/stat.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image/image.h"

namespace gs::render {
namespace {

constexpr png_uint_32 kMaxSide = 32768;                 // pixels; rejects absurd headers
constexpr std::size_t kMaxBytes = std::size_t{1} << 29; // decoded size limit (512 MiB; README "Input limits")
// Deflate expands at most about 1032:1, so a file of B bytes cannot hold more than this many
// bytes of image data: a header claiming more is a truncated file or a decompression bomb, and
// is refused before the pixel buffer is allocated.
constexpr double kMaxDeflateRatio = 1032.0;

struct PngCtx {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
};

void on_error(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<PngCtx*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof ctx->message, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // warnings (e.g. bad sRGB profile) are ignored

// ---- read stages -------------------------------------------------------------------------
// Stage 1: header and transformations. Returns false (message in ctx) on error.
bool read_header(PngCtx* ctx, std::FILE* f, png_uint_32* w, png_uint_32* h, int* channels, std::size_t* raw_rowbytes) {
  if (setjmp(png_jmpbuf(ctx->png))) return false;
  png_init_io(ctx->png, f);
  png_set_sig_bytes(ctx->png, 8);
  png_set_user_limits(ctx->png, kMaxSide, kMaxSide);
  png_read_info(ctx->png, ctx->info);
  int bit_depth = 0, color_type = 0;
  png_get_IHDR(ctx->png, ctx->info, w, h, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  *raw_rowbytes = png_get_rowbytes(ctx->png, ctx->info);  // as stored, before the transformations
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(ctx->png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(ctx->png);
  if (png_get_valid(ctx->png, ctx->info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(ctx->png);
  if (bit_depth == 16) png_set_strip_16(ctx->png);
  if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(ctx->png);
  png_set_interlace_handling(ctx->png);
  png_read_update_info(ctx->png, ctx->info);
  *channels = png_get_channels(ctx->png, ctx->info);
  return true;
}

// Stage 2: the pixels, into rows the caller allocated.
bool read_rows(PngCtx* ctx, png_bytepp rows) {
  if (setjmp(png_jmpbuf(ctx->png))) return false;
  png_read_image(ctx->png, rows);
  png_read_end(ctx->png, nullptr);
  return true;
}

// ---- write stage -------------------------------------------------------------------------
bool write_all(PngCtx* ctx, std::FILE* f, png_uint_32 w, png_uint_32 h, int channels, int level,
               png_bytepp rows) {
  if (setjmp(png_jmpbuf(ctx->png))) return false;
  png_init_io(ctx->png, f);
  png_set_compression_level(ctx->png, level);
  png_set_IHDR(ctx->png, ctx->info, w, h, 8, channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // No tIME or text chunks: the same pixels give the same bytes (for a given libpng/zlib).
  png_write_info(ctx->png, ctx->info);
  png_write_image(ctx->png, rows);
  png_write_end(ctx->png, nullptr);
  return true;
}

struct FileCloser {
  std::FILE* f;
  ~FileCloser() {
    if (f) std::fclose(f);
  }
};

}  // namespace

Image read_png(const std::string& path) {
  FileCloser file{std::fopen(path.c_str(), "rb")};
  if (!file.f) throw Error(path + ": cannot open PNG: " + std::strerror(errno));
  unsigned char sig[8] = {};
  if (std::fread(sig, 1, 8, file.f) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    throw Error(path + ": not a PNG file (bad signature)");

  PngCtx ctx;
  ctx.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
  if (!ctx.png) throw Error(path + ": out of memory creating the PNG reader");
  ctx.info = png_create_info_struct(ctx.png);
  struct Destroy {
    PngCtx* c;
    ~Destroy() { png_destroy_read_struct(&c->png, c->info ? &c->info : nullptr, nullptr); }
  } destroy{&ctx};
  if (!ctx.info) throw Error(path + ": out of memory creating the PNG reader");

  png_uint_32 w = 0, h = 0;
  int channels = 0;
  std::size_t raw_rowbytes = 0;
  if (!read_header(&ctx, file.f, &w, &h, &channels, &raw_rowbytes))
    throw Error(path + ": corrupt PNG: " + ctx.message);
  if (channels != 3 && channels != 4)
    throw Error(path + ": unsupported PNG layout (" + std::to_string(channels) + " channels after conversion)");
  const std::size_t bytes = std::size_t{w} * h * static_cast<std::size_t>(channels);
  if (w == 0 || h == 0 || bytes > kMaxBytes)
    throw Error(path + ": PNG too large or empty: " + std::to_string(w) + "x" + std::to_string(h) +
                " (at most " + std::to_string(kMaxBytes >> 20) + " MiB decoded)");
  struct stat st {};
  if (::fstat(::fileno(file.f), &st) == 0 && S_ISREG(st.st_mode)) {
    const double stored = double(h) * double(raw_rowbytes + 1);  // + the filter byte of each row
    if (stored > kMaxDeflateRatio * double(st.st_size) + 65536.0)
      throw Error(path + ": PNG header claims " + std::to_string(w) + "x" + std::to_string(h) + " pixels (" +
                  std::to_string(long(stored)) + " bytes of image data) but the file holds only " +
                  std::to_string(long(st.st_size)) +
                  " bytes, more than deflate can expand (1032:1): truncated, or a decompression bomb");
  }

  Image img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.channels = channels;
  img.pixels.resize(bytes);
  std::vector<png_bytep> rows(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = img.row(static_cast<int>(y));
  if (!read_rows(&ctx, rows.data())) throw Error(path + ": corrupt or truncated PNG: " + ctx.message);
  return img;
}

void write_png(const std::string& path, const Image& image, int zlib_level) {
  if (image.channels != 3 && image.channels != 4)
    throw Error(path + ": cannot write an image with " + std::to_string(image.channels) + " channels");
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
    throw Error(path + ": cannot write an image of " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " with " + std::to_string(image.pixels.size()) + " bytes");
  if (zlib_level < 0 || zlib_level > 9)
    throw Error(path + ": zlib level " + std::to_string(zlib_level) + " is outside 0..9");

  AtomicFile out(path);
  PngCtx ctx;
  ctx.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
  if (!ctx.png) throw Error(path + ": out of memory creating the PNG writer");
  ctx.info = png_create_info_struct(ctx.png);
  struct Destroy {
    PngCtx* c;
    ~Destroy() { png_destroy_write_struct(&c->png, c->info ? &c->info : nullptr); }
  } destroy{&ctx};
  if (!ctx.info) throw Error(path + ": out of memory creating the PNG writer");

  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.row(y));
  if (!write_all(&ctx, out.stream(), static_cast<png_uint_32>(image.width),
                 static_cast<png_uint_32>(image.height), image.channels, zlib_level, rows.data()))
    throw Error(path + ": PNG write failed: " + ctx.message);
  out.commit();
}

}  // namespace gs::render
