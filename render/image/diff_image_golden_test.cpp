// SPDX-License-Identifier: MIT
// A real golden test against tests/golden (label golden): the diff picture of a synthetic scene.
// It keeps diff_image()'s look stable and exercises the committed manifest end to end; it is also
// the example to copy: build the image, call check_golden, put r.message in the failure.
#include <gtest/gtest.h>

#include "render/image/compare.h"
#include "render/image/golden.h"

using gs::render::Image;

namespace {

// 96x64: a horizontal colour gradient with a dark 16x16 square at (x0, 24).
Image scene(int x0) {
  Image img{96, 64, 3, std::vector<std::uint8_t>(96 * 64 * 3)};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.row(y) + 3 * x;
      const bool square = x >= x0 && x < x0 + 16 && y >= 24 && y < 40;
      p[0] = square ? 20 : static_cast<std::uint8_t>(x * 255 / 95);
      p[1] = square ? 20 : static_cast<std::uint8_t>(y * 255 / 63);
      p[2] = square ? 20 : 160;
    }
  return img;
}

}  // namespace

TEST(DiffImageGolden, ShiftedSquare) {
  Image actual = scene(44);
  actual.row(5)[3 * 5] ^= 1;  // one within-tolerance difference (pale red)
  const Image diff = gs::render::diff_image(actual, scene(40));
  gs::render::GoldenOptions options;
  options.suite = "image";
  options.command = "render/image/diff_image_golden_test.cpp";
  options.renderer = "cpu";
  options.tolerance = gs::render::CompareOptions{0, 0.0};  // pure integer code: must be exact
  const auto r = gs::render::check_golden("diff_shifted_square", diff, options);
  EXPECT_TRUE(r.passed) << r.message;
}
