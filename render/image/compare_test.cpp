// SPDX-License-Identifier: MIT
// The comparator on images built inline; expected metrics are computed by hand in the comments.
#include <gtest/gtest.h>

#include "core/error.h"
#include "render/image/compare.h"

using gs::render::CompareOptions;
using gs::render::Image;

namespace {

Image solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, int channels = 3) {
  Image img{w, h, channels, {}};
  img.pixels.resize(static_cast<std::size_t>(w) * h * channels);
  for (std::size_t i = 0; i < img.pixels.size(); i += channels) {
    img.pixels[i] = r, img.pixels[i + 1] = g, img.pixels[i + 2] = b;
    if (channels == 4) img.pixels[i + 3] = 255;
  }
  return img;
}

void set(Image& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::uint8_t* p = img.row(y) + x * img.channels;
  p[0] = r, p[1] = g, p[2] = b;
}

// A black 64x64 image with a white 10x10 square whose top-left corner is at (x0, 20).
Image square_at(int x0) {
  Image img = solid(64, 64, 0, 0, 0);
  for (int y = 20; y < 30; ++y)
    for (int x = x0; x < x0 + 10; ++x) set(img, x, y, 255, 255, 255);
  return img;
}

}  // namespace

TEST(Compare, IdenticalPassesAtTierOne) {
  const Image a = square_at(20);
  const auto r = gs::render::compare(a, a);
  EXPECT_TRUE(r.passed);
  EXPECT_TRUE(r.identical);
  EXPECT_EQ(r.rms, 0.0);
  EXPECT_EQ(r.max_delta, 0);
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_EQ(r.max_x, -1);
  EXPECT_NE(r.message.find("identical"), std::string::npos) << r.message;
}

TEST(Compare, OnePixelChangeWithinTolerancePasses) {
  // 64x64 grey 100; pixel (5,7) becomes (102,101,100): deltas 2,1,0.
  // rms = sqrt((2^2 + 1^2) / (3*64*64)) = sqrt(5/12288) = 0.0201718; fraction = 1/4096 = 0.0244%.
  const Image expected = solid(64, 64, 100, 100, 100);
  Image actual = expected;
  set(actual, 5, 7, 102, 101, 100);
  const auto r = gs::render::compare(actual, expected);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_FALSE(r.identical);
  EXPECT_EQ(r.differing_pixels, 1);
  EXPECT_EQ(r.above_tolerance, 0);
  EXPECT_EQ(r.max_delta, 2);
  EXPECT_EQ(r.max_x, 5);
  EXPECT_EQ(r.max_y, 7);
  EXPECT_EQ(r.max_channel, 0);
  EXPECT_NEAR(r.rms, 0.0201718, 1e-6);
  EXPECT_NEAR(r.differing_fraction, 1.0 / 4096, 1e-12);
  EXPECT_NE(r.message.find("same within tolerance"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("x=5 y=7"), std::string::npos) << r.message;
}

TEST(Compare, DeltaAboveToleranceFails) {
  const Image expected = solid(64, 64, 100, 100, 100);
  Image actual = expected;
  set(actual, 63, 63, 100, 100, 103);  // one pixel, delta 3 > 2
  const auto r = gs::render::compare(actual, expected);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.max_delta, 3);
  EXPECT_EQ(r.max_channel, 2);
  EXPECT_EQ(r.above_tolerance, 1);
  EXPECT_TRUE(gs::render::compare(actual, expected, CompareOptions{3, 0.001}).passed);
}

TEST(Compare, TooManySmallDifferencesFail) {
  // 10 pixels off by 1 in red: fraction 10/4096 = 0.244% > 0.1%; rms = sqrt(10/12288) = 0.0285272.
  const Image expected = solid(64, 64, 100, 100, 100);
  Image actual = expected;
  for (int x = 0; x < 10; ++x) set(actual, x, 0, 101, 100, 100);
  const auto r = gs::render::compare(actual, expected);
  EXPECT_FALSE(r.passed) << r.message;
  EXPECT_EQ(r.max_delta, 1);
  EXPECT_EQ(r.differing_pixels, 10);
  EXPECT_EQ(r.above_tolerance, 0);
  EXPECT_NEAR(r.rms, 0.0285272, 1e-6);
  EXPECT_TRUE(gs::render::compare(actual, expected, CompareOptions{2, 0.003}).passed);
}

TEST(Compare, ShiftedSquareFails) {
  // A 10x10 white square moved 3 px right: columns 20-22 and 30-32 of rows 20-29 differ,
  // 60 pixels with delta 255 in every channel. rms = 255*sqrt(60/4096) = 30.8628.
  const auto r = gs::render::compare(square_at(23), square_at(20));
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.differing_pixels, 60);
  EXPECT_EQ(r.above_tolerance, 60);
  EXPECT_EQ(r.max_delta, 255);
  EXPECT_EQ(r.max_x, 20);
  EXPECT_EQ(r.max_y, 20);
  EXPECT_NEAR(r.rms, 30.8628, 1e-4);
  EXPECT_NE(r.message.find("DIFFERENT"), std::string::npos) << r.message;
}

TEST(Compare, SizeChangeFailsWithBothSizes) {
  const auto r = gs::render::compare(solid(64, 63, 0, 0, 0), solid(64, 64, 0, 0, 0));
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.same_size);
  EXPECT_NE(r.message.find("size mismatch"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("actual 64x63"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("expected 64x64"), std::string::npos) << r.message;
}

TEST(Compare, AlphaIsDropped) {
  Image rgba = solid(8, 8, 10, 20, 30, 4);
  rgba.pixels[3] = 0;  // a transparent pixel with the same colour
  const auto r = gs::render::compare(rgba, solid(8, 8, 10, 20, 30));
  EXPECT_TRUE(r.identical) << r.message;
}

TEST(Compare, InconsistentImageThrows) {
  Image bad{4, 4, 3, std::vector<std::uint8_t>(5)};
  EXPECT_THROW(gs::render::compare(bad, bad), gs::Error);
}

TEST(DiffImage, FadedExpectedWithRedDifferences) {
  const Image expected = solid(64, 64, 200, 200, 200);
  Image actual = expected;
  set(actual, 1, 1, 201, 200, 200);  // within tolerance
  set(actual, 2, 2, 0, 0, 0);        // far above
  const Image d = gs::render::diff_image(actual, expected);
  ASSERT_EQ(d.width, 64);
  ASSERT_EQ(d.height, 64);
  ASSERT_EQ(d.channels, 3);
  const std::uint8_t* same = d.row(0);
  EXPECT_EQ(same[0], 50);  // luma 200 / 4
  EXPECT_EQ(same[1], 50);
  EXPECT_EQ(same[2], 50);
  const std::uint8_t* pale = d.row(1) + 3;
  EXPECT_EQ(pale[0], 255);
  EXPECT_EQ(pale[1], 150);
  const std::uint8_t* red = d.row(2) + 6;
  EXPECT_EQ(red[0], 255);
  EXPECT_EQ(red[1], 0);
  EXPECT_EQ(red[2], 0);
}

TEST(DiffImage, SizeMismatchMarksOutsideOverlap) {
  const Image d = gs::render::diff_image(solid(4, 3, 0, 0, 0), solid(4, 4, 0, 0, 0));
  ASSERT_EQ(d.height, 4);
  EXPECT_EQ(d.row(2)[0], 0);    // overlap, identical: black faded stays 0
  EXPECT_EQ(d.row(3)[0], 255);  // row 3 exists only in expected
  EXPECT_EQ(d.row(3)[1], 0);
}

TEST(DeltaMap, MarksTheShiftedSquare) {
  // 64 px wide with 16 columns: cells of 4x8 px, 8 rows. The square spans rows 20-29 (cell rows
  // 2-3) and differs in columns 20-22 (cell 5) and 30-32 (cells 7 and 8), by 255 ('@').
  const std::string map = gs::render::delta_map(square_at(23), square_at(20), {}, 16);
  const std::string want =
      "  |                |\n"
      "  |                |\n"
      "  |     @ @@       |\n"
      "  |     @ @@       |\n"
      "  |                |\n"
      "  |                |\n"
      "  |                |\n"
      "  |                |";
  EXPECT_EQ(map, want);
  const std::string wide = gs::render::delta_map(square_at(23), square_at(20));  // 48 columns
  EXPECT_NE(gs::render::compare(square_at(23), square_at(20)).message.find(wide), std::string::npos);
  EXPECT_EQ(gs::render::delta_map(solid(4, 4, 0, 0, 0), solid(4, 5, 0, 0, 0)), "");
  // 64 px in at most 48 columns: cells of 2 px, so 32 columns, none past the image.
  EXPECT_EQ(wide.find('\n'), std::string::size_type{2 + 32 + 2});
}
