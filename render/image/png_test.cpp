// SPDX-License-Identifier: MIT
// PNG round trips, conversions, bad-file errors and pixel_sha256.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image/image.h"

namespace fs = std::filesystem;
using gs::render::Image;

namespace {

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("gs_png_test_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

Image pattern(int w, int h, int channels) {
  Image img{w, h, channels, {}};
  img.pixels.resize(static_cast<std::size_t>(w) * h * channels);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<std::uint8_t>((i * 37 + i / 7) & 255);
  return img;
}

// Expects read_png(path) to throw a gs::Error whose message names the file.
void expect_png_error(const std::string& path, const std::string& fragment) {
  try {
    gs::render::read_png(path);
    FAIL() << "read_png(" << path << ") did not throw";
  } catch (const gs::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

}  // namespace

TEST(Png, RgbRoundTripIsPixelExact) {
  const auto dir = temp_dir();
  const Image img = pattern(37, 23, 3);  // odd sizes: no accidental row padding
  for (int level : {0, 1, 6, 9}) {
    const std::string path = (dir / ("rgb" + std::to_string(level) + ".png")).string();
    gs::render::write_png(path, img, level);
    const Image back = gs::render::read_png(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.channels, 3);
    EXPECT_EQ(back.pixels, img.pixels) << "level " << level;
  }
  fs::remove_all(dir);
}

TEST(Png, RgbaRoundTripKeepsAlpha) {
  const auto dir = temp_dir();
  const Image img = pattern(16, 9, 4);
  const std::string path = (dir / "rgba.png").string();
  gs::render::write_png(path, img);
  const Image back = gs::render::read_png(path);
  EXPECT_EQ(back.channels, 4);
  EXPECT_EQ(back.pixels, img.pixels);
  // No temporary file is left beside the output.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(Png, SixteenBitGreyIsConvertedToRgb8) {
  // Written with libpng directly: a 3x1 16-bit grey image, values 0x0000, 0x80FF, 0xFFFF.
  const auto dir = temp_dir();
  const std::string path = (dir / "grey16.png").string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, 3, 1, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_byte row[6] = {0x00, 0x00, 0x80, 0xFF, 0xFF, 0xFF};  // big-endian samples
  png_write_row(png, row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);

  const Image back = gs::render::read_png(path);
  ASSERT_EQ(back.channels, 3);
  const std::vector<std::uint8_t> want = {0, 0, 0, 0x80, 0x80, 0x80, 255, 255, 255};
  EXPECT_EQ(back.pixels, want);
  fs::remove_all(dir);
}

TEST(Png, MissingFileNamesTheFile) { expect_png_error("/nonexistent/dir/none.png", "cannot open"); }

TEST(Png, RandomBytesAreAClearError) {
  const auto dir = temp_dir();
  std::mt19937 rng(12345);
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 255);
  const std::string plain = (dir / "noise.png").string();
  gs::write_file_atomic(plain, noise);
  expect_png_error(plain, "not a PNG");
  // The same noise behind a valid signature reaches libpng itself.
  const std::string sig = (dir / "sig_noise.png").string();
  gs::write_file_atomic(sig, std::string("\x89PNG\r\n\x1a\n", 8) + noise);
  expect_png_error(sig, sig + ": byte 8: chunk '");  // the first chunk after the signature
  fs::remove_all(dir);
}

TEST(Png, TruncatedFileIsAClearError) {
  const auto dir = temp_dir();
  const std::string good = (dir / "good.png").string();
  gs::render::write_png(good, pattern(64, 64, 3), 0);
  const std::string bytes = gs::read_file(good);
  const std::string cut = (dir / "cut.png").string();
  gs::write_file_atomic(cut, bytes.substr(0, bytes.size() / 2));
  expect_png_error(cut, "truncated");
  expect_png_error(cut, ": chunk 'IDAT': ");
  // Cut inside the header too.
  gs::write_file_atomic(cut, bytes.substr(0, 20));
  expect_png_error(cut, cut + ": byte 8: chunk 'IHDR': truncated: the file ends at byte 20");
  fs::remove_all(dir);
}

TEST(Png, WriteRejectsInconsistentImage) {
  Image bad{4, 4, 3, std::vector<std::uint8_t>(10)};
  EXPECT_THROW(gs::render::write_png("/tmp/never_written.png", bad), gs::Error);
  EXPECT_FALSE(fs::exists("/tmp/never_written.png"));
  EXPECT_THROW(gs::render::write_png("/tmp/never_written.png", pattern(2, 2, 3), 12), gs::Error);
}

TEST(PixelSha256, KnownTinyImage) {
  // Verified in a shell: printf '2x1:\xff\x00\x00\x00\x00\xff' | sha256sum
  const Image rgb{2, 1, 3, {255, 0, 0, 0, 0, 255}};
  EXPECT_EQ(gs::render::pixel_sha256(rgb), "d398231b075f702953c1676ae38693b3de3b257ad049c29a050543d35924d467");
  // Alpha is dropped: the same colours with any alpha give the same hash.
  const Image rgba{2, 1, 4, {255, 0, 0, 7, 0, 0, 255, 200}};
  EXPECT_EQ(gs::render::pixel_sha256(rgba), gs::render::pixel_sha256(rgb));
  // The size is part of the digest: 1x2 with the same bytes differs.
  const Image tall{1, 2, 3, {255, 0, 0, 0, 0, 255}};
  EXPECT_NE(gs::render::pixel_sha256(tall), gs::render::pixel_sha256(rgb));
}

TEST(Png, MutatedFilesNeverCrash) {
  // 300 copies of a valid PNG with 1-8 random bytes overwritten (fixed seed): each must either
  // decode to an image of the header's size or throw gs::Error; anything else is a bug.
  const auto dir = temp_dir();
  const std::string good = (dir / "good.png").string();
  gs::render::write_png(good, pattern(40, 30, 4), 6);
  const std::string bytes = gs::read_file(good);
  std::mt19937 rng(2016);
  int errors = 0;
  for (int i = 0; i < 300; ++i) {
    std::string m = bytes;
    const int n = 1 + static_cast<int>(rng() % 8);
    for (int k = 0; k < n; ++k) m[rng() % m.size()] = static_cast<char>(rng() & 255);
    const std::string path = (dir / "m.png").string();
    gs::write_file_atomic(path, m);
    try {
      const Image img = gs::render::read_png(path);
      EXPECT_EQ(img.pixels.size(), static_cast<std::size_t>(img.width) * img.height * img.channels);
    } catch (const gs::Error&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 200);  // CRCs catch almost every mutation
  fs::remove_all(dir);
}
