// SPDX-License-Identifier: MIT
// Frame PNGs read back pixel for pixel; the writer pool writes every frame and reports errors;
// contact sheets lay tiles out where they belong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.h"
#include "render/frame_png.h"
#include "render/png_pool.h"
#include "render/sheet.h"

namespace gs::render {
namespace {

namespace fs = std::filesystem;

Image pattern(int w, int h, int seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = 3;
  img.pixels.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<std::uint8_t>((i * 7 + seed * 31) ^ (i >> 5));
  return img;
}

std::string temp_dir(const char* name) {
  const std::string d =
      (fs::temp_directory_path() / ("gs_frame_png_" + std::to_string(getpid()) + "_" + name)).string();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(FramePngTest, RoundTripsPixelsAtEveryLevel) {
  const std::string dir = temp_dir("roundtrip");
  const Image img = pattern(97, 31, 1);  // odd sizes: no row padding assumptions
  for (int level : {0, 1, 3, 9}) {
    const std::string p = dir + "/f" + std::to_string(level) + ".png";
    write_frame_png(p, img, level);
    const Image back = read_png(p);
    ASSERT_EQ(back.width, 97);
    ASSERT_EQ(back.height, 31);
    ASSERT_EQ(back.channels, 3);
    EXPECT_EQ(back.pixels, img.pixels) << "level " << level;
  }
  fs::remove_all(dir);
}

TEST(FramePngTest, BadInputsThrow) {
  const std::string dir = temp_dir("bad");
  EXPECT_THROW(write_frame_png(dir + "/missing/sub/dir/f.png", pattern(4, 4, 0)), Error);
  Image empty;
  EXPECT_THROW(write_frame_png(dir + "/e.png", empty), Error);
  EXPECT_THROW(write_frame_png(dir + "/l.png", pattern(4, 4, 0), 12), Error);
  EXPECT_FALSE(fs::exists(dir + "/e.png"));
  fs::remove_all(dir);
}

TEST(PngWriterPoolTest, WritesEveryFrame) {
  const std::string dir = temp_dir("pool");
  {
    PngWriterPool pool(2, 1, 3);
    for (int i = 0; i < 12; ++i) pool.submit(dir + "/f" + std::to_string(i) + ".png", pattern(64, 40, i));
    pool.finish();
    EXPECT_EQ(pool.written(), 12);
  }
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(read_png(dir + "/f" + std::to_string(i) + ".png").pixels, pattern(64, 40, i).pixels) << i;
  }
  fs::remove_all(dir);
}

TEST(PngWriterPoolTest, ReportsAWriteError) {
  const std::string dir = temp_dir("poolerr");
  PngWriterPool pool(2, 1);
  pool.submit(dir + "/no/such/dir/f.png", pattern(8, 8, 0));
  EXPECT_THROW(pool.finish(), Error);
  pool.submit(dir + "/ok.png", pattern(8, 8, 0));  // the pool keeps working afterwards
  pool.finish();
  EXPECT_TRUE(fs::exists(dir + "/ok.png"));
  fs::remove_all(dir);
}

TEST(SheetTest, TilesAreLaidOutInAGrid) {
  std::vector<SheetTile> tiles;
  for (int i = 0; i < 3; ++i) {
    Image t;
    t.width = 40;
    t.height = 30;
    t.pixels.assign(40 * 30 * 3, static_cast<std::uint8_t>(50 * (i + 1)));
    tiles.push_back({t, ""});
  }
  SheetOptions o;
  o.columns = 2;
  o.gap_px = 4;
  const Image s = compose_sheet(tiles, o);
  EXPECT_EQ(s.width, 2 * 40 + 3 * 4);
  EXPECT_EQ(s.height, 2 * 30 + 3 * 4);
  auto at = [&](int x, int y) { return s.row(y)[3 * x]; };
  EXPECT_EQ(at(4 + 20, 4 + 15), 50);                     // tile 0
  EXPECT_EQ(at(4 + 40 + 4 + 20, 4 + 15), 100);           // tile 1, right of it
  EXPECT_EQ(at(4 + 20, 4 + 30 + 4 + 15), 150);           // tile 2, second row
  EXPECT_EQ(at(2, 2), 255);                              // gap
  EXPECT_EQ(at(4 + 40 + 4 + 20, 4 + 30 + 4 + 15), 255);  // empty cell
  tiles[1].image.width = 41;
  EXPECT_THROW(compose_sheet(tiles, o), Error);
  EXPECT_THROW(compose_sheet({}, o), Error);
}

TEST(SheetTest, LabelsAreDrawn) {
  Image t;
  t.width = 200;
  t.height = 120;
  t.pixels.assign(200 * 120 * 3, 200);
  const Image s = compose_sheet({{t, "t = 12.0 s"}});
  int dark = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 120; ++x) dark += s.row(y)[3 * x] < 100 ? 1 : 0;
  EXPECT_GT(dark, 30);
}

}  // namespace
}  // namespace gs::render
