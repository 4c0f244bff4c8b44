// SPDX-License-Identifier: MIT
// The PNG reader of `compare-images` (render/image/image.h: read_png, then the comparison the
// command makes). The input is a PNG file's bytes.
// Properties of an accepted image: 3 or 4 channels, pixels sized width*height*channels; it
// compares equal to itself, and its pixel hash is stable.
#include <string>

#include "core/error.h"
#include "render/image/compare.h"
#include "render/image/image.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {

int png_reader(const std::uint8_t* data, std::size_t size) {
  const std::string path = Scratch::get().write("fuzz.png", as_text(data, size));
  render::Image img;
  try {
    img = render::read_png(path);
  } catch (const gs::Error&) {
    return 0;
  }
  GS_FUZZ_CHECK(img.channels == 3 || img.channels == 4, "RGB or RGBA");
  GS_FUZZ_CHECK(img.width > 0 && img.height > 0, "not empty");
  GS_FUZZ_CHECK(img.pixels.size() == std::size_t(img.width) * std::size_t(img.height) * std::size_t(img.channels),
                "pixels sized width*height*channels");
  if (img.pixels.size() <= (1u << 22)) {
    const auto r = render::compare(img, img);
    GS_FUZZ_CHECK(r.passed && r.identical && r.max_delta == 0, "an image equals itself");
    GS_FUZZ_CHECK(render::pixel_sha256(img) == render::pixel_sha256(img), "a stable pixel hash");
  }
  return 0;
}

}  // namespace gs::fuzz
