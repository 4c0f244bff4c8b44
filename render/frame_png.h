// SPDX-License-Identifier: MIT
// write_frame_png: the PNG writer for rendered frames, tuned for speed.
//
// Why it exists beside gs::render::write_png (render/image/image.h): frames are flat-coloured
// graphics, and libpng's default adaptive row filtering triples the encoding time for them while
// making the files LARGER. Measured on a 1280x720 line-task frame (2-core EPYC):
//   zlib 1: adaptive filters 30.8 ms / 59.5 kB,  no filter 11.2 ms / 51.2 kB
//   zlib 3: adaptive filters 34.0 ms / 56.7 kB,  no filter 11.3 ms / 45.8 kB
//   zlib 6: adaptive filters 41.0 ms / 44.1 kB,  no filter 18.8 ms / 33.7 kB
// So frames use no row filter at zlib level 3 by default: as fast as level 1 and 11 % smaller.
// The output is an ordinary 8-bit RGB PNG, read back by read_png like any other, and written
// atomically (temporary file + fsync + rename).
#pragma once

#include <string>

#include "render/image/image.h"

namespace gs::render {

inline constexpr int kFrameZlibLevel = 3;

/// Writes an RGB/RGBA image as PNG with no row filter. Throws gs::Error naming the file.
void write_frame_png(const std::string& path, const Image& image, int zlib_level = kFrameZlibLevel);

}  // namespace gs::render
