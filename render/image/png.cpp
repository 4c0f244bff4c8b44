// SPDX-License-Identifier: MIT
// PNG input/output through libpng's full API.
//
// Error handling: libpng reports errors by calling an error callback that must not return. We
// longjmp out of it. To keep that well defined in C++, every setjmp sits in a small function
// ("stage") whose locals are all trivial and which allocates nothing: the C++ objects (pixel
// buffer, row pointers, the AtomicFile) live in the callers and are sized between stages, so a
// longjmp never skips a destructor. The error text is copied into a fixed char buffer.
//
// Positions: a PNG has no lines, so an error names the byte offset and the chunk instead:
// "a.png: byte 33: chunk 'IDAT': <libpng's message>". Reads go through a callback that counts the
// bytes and notes where each chunk starts (libpng tells it when it reads a chunk's header), so
// the error callback knows both; the offset is that of the chunk's length field.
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
#include <fmt/format.h>

#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image/image.h"

namespace gs::render {
namespace {

constexpr png_uint_32 kMaxSide = 32768;                  // pixels; rejects absurd headers
constexpr std::size_t kMaxBytes = std::size_t{1} << 29;  // decoded size limit (512 MiB; README "Input limits")
// Deflate expands at most about 1032:1, so a file of B bytes cannot hold more than this many
// bytes of image data: a header claiming more is a truncated file or a decompression bomb, and
// is refused before the pixel buffer is allocated.
constexpr double kMaxDeflateRatio = 1032.0;
// Largest ancillary chunk (text, ICC profile, ...) libpng may buffer; image data is not buffered whole.
constexpr png_alloc_size_t kMaxChunkBytes = png_alloc_size_t{16} << 20;

struct PngCtx {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
  // Reading: where we are in the file.
  std::FILE* file = nullptr;
  unsigned long long offset = 0;        // bytes read so far (the signature included)
  unsigned long long chunk_offset = 0;  // where the chunk being read starts
  unsigned long long chunk_length = 0;  // its declared data length
  char chunk[5] = "";                   // its type ("" while its header is read)
  long long file_size = -1;             // bytes in the file; -1 when not a regular file
  char io_message[160] = "";            // a read failure, handed to png_error
  char warning[160] = "";               // libpng's last warning in this chunk (the detail of an error)
};

// libpng states the detail of some errors in a warning just before ("Image width is zero in
// IHDR", then "Invalid IHDR data"): a warning of the same chunk is appended to the error.
void on_error(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<PngCtx*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof ctx->message, ctx->warning[0] ? "%s (%s)" : "%s%s", msg ? msg : "libpng error",
                ctx->warning);
  png_longjmp(png, 1);
}
// Other warnings (e.g. a known incorrect sRGB profile) do not stop the reading.
void on_warning(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<PngCtx*>(png_get_error_ptr(png));
  std::snprintf(ctx->warning, sizeof ctx->warning, "%s", msg ? msg : "");
}

// Stops the reading: the file ends at byte `end`, inside the chunk being read.
[[noreturn]] void truncated(png_structp png, PngCtx* ctx, unsigned long long end) {
  std::snprintf(
      ctx->io_message, sizeof ctx->io_message,
      "truncated: the file ends at byte %llu, %llu bytes before the end of this chunk (%llu data bytes + CRC)", end,
      ctx->chunk_offset + 12 + ctx->chunk_length - end, ctx->chunk_length);
  png_error(png, ctx->io_message);
}

// libpng's read callback: counts bytes and notes each chunk's start, length and type. A short
// read is a truncated file: it says where the file ends, and how much of the chunk is missing.
void on_read(png_structp png, png_bytep data, png_size_t n) {
  auto* ctx = static_cast<PngCtx*>(png_get_io_ptr(png));
  const bool header = (png_get_io_state(png) & PNG_IO_MASK_LOC) == PNG_IO_CHUNK_HDR;
  if (header) {
    ctx->chunk_offset = ctx->offset;
    ctx->chunk_length = 0;
    ctx->chunk[0] = '\0';
    ctx->warning[0] = '\0';
  }
  const std::size_t got = std::fread(data, 1, n, ctx->file);
  ctx->offset += got;
  if (header && got == 8) {
    ctx->chunk_length =
        (png_uint_32(data[0]) << 24) | (png_uint_32(data[1]) << 16) | (png_uint_32(data[2]) << 8) | data[3];
    for (int k = 0; k < 4; ++k) {
      const char c = char(data[4 + k]);
      ctx->chunk[k] = ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) ? c : '?';
    }
    ctx->chunk[4] = '\0';
    // A length beyond the end of the file is refused here, before libpng allocates for it
    // (it buffers an ancillary chunk whole: a declared 2 GB tEXt would be 2 GB of memory). A
    // length beyond 2^31 - 1 is libpng's to refuse ("PNG unsigned integer out of range").
    if (ctx->chunk_length <= PNG_UINT_31_MAX) {
      if (ctx->file_size >= 0 && ctx->chunk_offset + 12 + ctx->chunk_length > (unsigned long long)ctx->file_size)
        truncated(png, ctx, (unsigned long long)ctx->file_size);
      // The same bound on a chunk libpng would buffer whole when the file's end is unknown (a pipe).
      if (ctx->chunk_length > kMaxChunkBytes && std::strcmp(ctx->chunk, "IDAT") != 0) {
        std::snprintf(ctx->io_message, sizeof ctx->io_message,
                      "the chunk declares %llu data bytes; at most %llu are read for a chunk other than IDAT",
                      ctx->chunk_length, (unsigned long long)kMaxChunkBytes);
        png_error(png, ctx->io_message);
      }
    }
  }
  if (got == n) return;
  if (header) {
    std::snprintf(ctx->io_message, sizeof ctx->io_message,
                  "truncated: the file ends at byte %llu, inside a chunk's length and type", ctx->offset);
    png_error(png, ctx->io_message);
  }
  truncated(png, ctx, ctx->offset);
}

// "PATH: byte N: FIELD: MESSAGE", the binary counterpart of gs::input_error's "FILE:LINE: field 'F': ".
[[noreturn]] void fail(const std::string& path, unsigned long long byte, const std::string& field,
                       const std::string& message) {
  throw Error(fmt::format("{}: byte {}: {}: {}", path, byte, field, message));
}
// The chunk being read when libpng stopped.
[[noreturn]] void fail_at_chunk(const std::string& path, const PngCtx& ctx) {
  fail(path, ctx.chunk_offset, ctx.chunk[0] ? fmt::format("chunk '{}'", ctx.chunk) : std::string("chunk header"),
       ctx.message);
}

// ---- read stages -------------------------------------------------------------------------
// Stage 1: header and transformations. Returns false (message in ctx) on error.
bool read_header(PngCtx* ctx, png_uint_32* w, png_uint_32* h, int* channels, std::size_t* raw_rowbytes) {
  if (setjmp(png_jmpbuf(ctx->png))) return false;
  png_set_read_fn(ctx->png, ctx, on_read);
  png_set_sig_bytes(ctx->png, 8);
  png_set_user_limits(ctx->png, kMaxSide, kMaxSide);
  png_set_chunk_malloc_max(ctx->png, kMaxChunkBytes);  // when the file's size is not known (a pipe)
  png_read_info(ctx->png, ctx->info);
  int bit_depth = 0, color_type = 0;
  png_get_IHDR(ctx->png, ctx->info, w, h, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  *raw_rowbytes = png_get_rowbytes(ctx->png, ctx->info);  // as stored, before the transformations
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(ctx->png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(ctx->png);
  if (png_get_valid(ctx->png, ctx->info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(ctx->png);
  if (bit_depth == 16) png_set_strip_16(ctx->png);
  if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(ctx->png);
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
bool write_all(PngCtx* ctx, std::FILE* f, png_uint_32 w, png_uint_32 h, int channels, int level, png_bytepp rows) {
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
  const std::size_t sig_got = std::fread(sig, 1, 8, file.f);
  if (sig_got == 0) fail(path, 0, "signature", "empty file, not a PNG file");
  if (png_sig_cmp(sig, 0, sig_got) != 0) fail(path, 0, "signature", "not a PNG file (bad signature)");
  if (sig_got < 8)
    fail(path, sig_got, "signature",
         fmt::format("truncated: the file ends after {} of the 8 signature bytes (not a PNG file)", sig_got));

  PngCtx ctx;
  ctx.file = file.f;
  ctx.offset = 8;
  struct stat st {};
  if (::fstat(::fileno(file.f), &st) == 0 && S_ISREG(st.st_mode)) ctx.file_size = st.st_size;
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
  if (!read_header(&ctx, &w, &h, &channels, &raw_rowbytes)) fail_at_chunk(path, ctx);
  // What the header declares is checked against the header (IHDR is always the first chunk, at byte 8).
  const auto bad_header = [&](const std::string& why) { fail(path, 8, "chunk 'IHDR'", why); };
  if (channels != 3 && channels != 4)
    bad_header("unsupported PNG layout (" + std::to_string(channels) + " channels after conversion)");
  const std::size_t bytes = std::size_t{w} * h * static_cast<std::size_t>(channels);
  if (w == 0 || h == 0 || bytes > kMaxBytes)
    bad_header("PNG too large or empty: " + std::to_string(w) + "x" + std::to_string(h) + " (at most " +
               std::to_string(kMaxBytes >> 20) + " MiB decoded)");
  if (ctx.file_size >= 0) {
    const double stored = double(h) * double(raw_rowbytes + 1);  // + the filter byte of each row
    if (stored > kMaxDeflateRatio * double(ctx.file_size) + 65536.0)
      bad_header("PNG header claims " + std::to_string(w) + "x" + std::to_string(h) + " pixels (" +
                 std::to_string(long(stored)) + " bytes of image data) but the file holds only " +
                 std::to_string(ctx.file_size) +
                 " bytes, more than deflate can expand (1032:1): truncated, or a decompression bomb");
  }

  Image img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.channels = channels;
  img.pixels.resize(bytes);
  std::vector<png_bytep> rows(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = img.row(static_cast<int>(y));
  if (!read_rows(&ctx, rows.data())) fail_at_chunk(path, ctx);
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
  if (!write_all(&ctx, out.stream(), static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
                 image.channels, zlib_level, rows.data()))
    throw Error(path + ": PNG write failed: " + ctx.message);
  out.commit();
}

}  // namespace gs::render
