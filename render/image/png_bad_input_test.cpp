// SPDX-License-Identifier: MIT
// The bad-input catalogue for PNG files (issue 9): read_png() refuses every malformed file with
// gs::Error naming the file and the reason, without crashing, hanging or allocating for a
// header's claims that the file cannot back (decompression bombs).
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image/image.h"

namespace gs::render {
namespace {

namespace fs = std::filesystem;

const std::string kSig("\x89PNG\r\n\x1a\n", 8);

std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}
std::string be32(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}
std::string chunk(const std::string& type, const std::string& data) {
  return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}
// IHDR: width, height, bit depth, colour type (0 grey, 2 RGB, 6 RGBA).
std::string ihdr(std::uint32_t w, std::uint32_t h, int depth = 8, int colour = 2) {
  return chunk("IHDR", be32(w) + be32(h) + std::string{char(depth), char(colour), 0, 0, 0});
}

std::string dir() {
  static const std::string d = [] {
    auto p = fs::temp_directory_path() / ("gs_pngbad_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p.string();
  }();
  return d;
}

std::string valid_png() {
  Image img;
  img.width = 40;
  img.height = 30;
  img.pixels.resize(40 * 30 * 3);
  std::mt19937 g(5);
  for (auto& p : img.pixels) p = std::uint8_t(g());  // incompressible: a long IDAT
  const std::string path = dir() + "/valid.png";
  write_png(path, img, 6);
  return read_file(path);
}

struct Case {
  const char* name;
  std::string bytes;
  std::vector<std::string> expected;  // "@" at the start = the file's path
};

TEST(PngBadInput, Catalogue) {
  const std::string good = valid_png();
  ASSERT_GT(good.size(), 3000u);
  const std::size_t idat = good.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  std::mt19937 g(9);
  std::string noise(3000, ' ');
  for (auto& c : noise) c = char(g());
  const std::string iend = chunk("IEND", "");
  const std::vector<Case> cases = {
      // truncated files
      {"only_signature", kSig, {"@:", "corrupt PNG"}},
      {"cut_in_signature", kSig.substr(0, 5), {"@:", "not a PNG file"}},
      {"cut_in_ihdr", good.substr(0, 20), {"@:", "corrupt PNG"}},
      {"cut_in_idat", good.substr(0, idat + 200), {"@:", "truncated"}},
      {"cut_before_iend", good.substr(0, good.size() - 12), {"@:", "truncated"}},
      // wrong types: other formats under a .png name
      {"jpeg", std::string("\xff\xd8\xff\xe0\0\x10JFIF\0", 11) + noise, {"@:", "not a PNG file (bad signature)"}},
      {"gif", "GIF89a" + noise, {"@:", "not a PNG file"}},
      {"text", "width,height\n40,30\n", {"@:", "not a PNG file"}},
      {"bad_colour_type", kSig + ihdr(4, 4, 8, 5) + iend, {"@:", "corrupt PNG"}},
      {"bad_bit_depth", kSig + ihdr(4, 4, 7, 2) + iend, {"@:", "corrupt PNG"}},
      {"bad_crc", kSig + ihdr(4, 4).substr(0, 20) + "XXXX" + iend, {"@:", "corrupt PNG", "CRC"}},
      // negative and zero sizes (IHDR fields are unsigned 31-bit), and absurd ones
      {"width_zero", kSig + ihdr(0, 4) + iend, {"@:", "corrupt PNG"}},
      {"height_negative", kSig + ihdr(4, 0x80000000u) + iend, {"@:", "corrupt PNG"}},
      {"width_1e7", kSig + ihdr(10000000, 1) + iend, {"@:", "corrupt PNG"}},
      // a header that claims far more pixels than the file can hold
      {"too_large_decoded", kSig + ihdr(16000, 16000, 8, 2) + chunk("IDAT", "x") + iend, {"@:", "PNG too large", "512 MiB"}},
      {"decompression_bomb", kSig + ihdr(10000, 10000, 8, 0) + chunk("IDAT", noise.substr(0, 50)) + iend,
       {"@:", "claims 10000x10000 pixels", "more than deflate can expand", "decompression bomb"}},
      // binary garbage after a valid signature and header, including NUL bytes
      {"garbage_after_signature", kSig + noise, {"@:", "corrupt PNG"}},
      {"garbage_idat", kSig + ihdr(40, 30) + chunk("IDAT", noise) + iend, {"@:", "corrupt or truncated PNG"}},
      {"nul_chunks", kSig + ihdr(4, 4) + std::string(64, '\0'), {"@:", "corrupt"}},
      // an empty file
      {"empty", "", {"@:", "not a PNG file"}},
  };
  for (const auto& c : cases) {
    const std::string path = dir() + "/" + c.name + ".png";
    std::ofstream(path, std::ios::binary) << c.bytes;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      (void)read_png(path);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const Error& e) {
      const std::string what = e.what();
      for (std::string f : c.expected) {
        if (f.rfind("@", 0) == 0) f = path + f.substr(1);
        EXPECT_NE(what.find(f), std::string::npos) << c.name << ": '" << f << "' not in: " << what;
      }
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << c.name;
  }
  // The valid file itself decodes.
  const std::string path = dir() + "/valid_again.png";
  std::ofstream(path, std::ios::binary) << good;
  EXPECT_EQ(read_png(path).width, 40);
}

// A 1 GB file (sparse: a valid start, then NUL bytes) is refused at the first bad chunk, quickly.
TEST(PngBadInput, OneGigabyteFileStopsEarly) {
  const std::string path = dir() + "/sparse_1gb.png";
  const std::string head = kSig + ihdr(40, 30);
  {
    int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::write(fd, head.data(), head.size()), ssize_t(head.size()));
    ASSERT_EQ(::ftruncate(fd, off_t(1) << 30), 0);
    ::close(fd);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::string what;
  try {
    (void)read_png(path);
  } catch (const Error& e) {
    what = e.what();
  }
  fs::remove(path);
  EXPECT_NE(what.find(path + ": corrupt"), std::string::npos) << what;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

}  // namespace
}  // namespace gs::render
