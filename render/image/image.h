// SPDX-License-Identifier: MIT
// gs::render::Image: an 8-bit RGB or RGBA raster, rows top-down, and its PNG input/output.
//
// Why it exists: frames, contact sheets, plots and golden baselines all pass through one image
// type, so that comparison is of decoded pixels (never of PNG bytes, which change with zlib).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gs::render {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;                  ///< 3 = RGB, 4 = RGBA
  std::vector<std::uint8_t> pixels;  ///< width*height*channels bytes, row 0 = top row

  std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width * channels; }
  const std::uint8_t* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * width * channels; }
};

/// Reads a PNG (any bit depth / colour type libpng can convert) into 8-bit RGB or RGBA
/// (RGBA only if the file has alpha). Throws gs::Error naming the file on a missing, corrupt
/// or truncated PNG; never crashes.
Image read_png(const std::string& path);

/// Writes an 8-bit RGB/RGBA PNG atomically (temporary file + rename).
/// zlib_level: 0 (none) .. 9 (smallest). The default 1 is deliberate: frames are written in bulk
/// and level 1 encodes several times faster than 6 for a file only modestly larger (measured by
/// compare_bench.cpp, see BENCHMARKS.md); golden baselines, which live in git, use 9.
/// No tIME/text chunks are written, so equal pixels give equal bytes for a given libpng/zlib.
/// Throws gs::Error naming the file on an inconsistent image, a bad level or an I/O failure.
void write_png(const std::string& path, const Image& image, int zlib_level = 1);

/// Lowercase hex SHA-256 of the decoded pixels (RGB, alpha dropped), prefixed by "WxH:" in the
/// digest input so that two images of different size never share a hash.
std::string pixel_sha256(const Image& image);

}  // namespace gs::render
