// SPDX-License-Identifier: MIT
// The bad-input catalogue for PNG files: read_png() refuses every malformed file with
// gs::Error naming the file, the byte offset and the chunk (a PNG has no lines: "a.png: byte 33:
// chunk 'IDAT': reason"), without crashing, hanging or allocating for a header's claims that the
// file cannot back (decompression bombs).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/testing/bad_input.h"
#include "render/image/image.h"

namespace gs::render {
namespace {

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

const std::string& dir() {
  static const std::string d = test::temp_dir("pngbad");
  return d;
}

void load(const std::string& path) { (void)read_png(path); }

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

TEST(PngBadInput, Catalogue) {
  const std::string good = valid_png();
  ASSERT_GT(good.size(), 3000u);
  // The file our writer makes: signature (8 bytes), IHDR (25), one IDAT from byte 33, IEND.
  ASSERT_EQ(good.substr(37, 4), "IDAT");
  const std::uint32_t idat_len = (std::uint32_t(std::uint8_t(good[33])) << 24) |
                                 (std::uint32_t(std::uint8_t(good[34])) << 16) |
                                 (std::uint32_t(std::uint8_t(good[35])) << 8) | std::uint8_t(good[36]);
  const std::size_t iend_at = 33 + 12 + idat_len;
  ASSERT_EQ(good.size(), iend_at + 12);
  ASSERT_EQ(good.substr(iend_at + 4, 4), "IEND");
  const std::string noise = test::garbage(3000, 9, 1500);
  const std::string iend = chunk("IEND", "");
  const std::string head = kSig + ihdr(4, 4);  // 33 bytes
  std::string bad_idat_crc = good;
  bad_idat_crc[iend_at - 1] ^= 0x55;  // the last byte of IDAT's CRC
  const std::vector<test::BadInput> cases = {
      // truncated files: where the file ends, in which chunk, how much of it is missing
      {"only_signature",
       kSig,
       {"@: byte 8: chunk header: truncated: the file ends at byte 8, inside a chunk's length and type"}},
      {"cut_in_signature",
       kSig.substr(0, 5),
       {"@: byte 5: signature: truncated", "after 5 of the 8 signature bytes", "not a PNG file"}},
      {"cut_in_chunk_header", good.substr(0, 12), {"@: byte 8: chunk header: truncated: the file ends at byte 12"}},
      {"cut_in_ihdr",
       good.substr(0, 20),
       {"@: byte 8: chunk 'IHDR': truncated: the file ends at byte 20, 13 bytes before the end of this chunk (13 data "
        "bytes + CRC)"}},
      {"cut_in_idat",
       good.substr(0, 237),
       {"@: byte 33: chunk 'IDAT': truncated: the file ends at byte 237, " + std::to_string(iend_at - 237) +
        " bytes before the end of this chunk (" + std::to_string(idat_len) + " data bytes + CRC)"}},
      {"cut_before_iend",
       good.substr(0, iend_at),
       {"@: byte " + std::to_string(iend_at) + ": chunk header: truncated: the file ends at byte " +
        std::to_string(iend_at)}},
      {"cut_in_iend",
       good.substr(0, good.size() - 2),
       {"@: byte " + std::to_string(iend_at) + ": chunk 'IEND': truncated: the file ends at byte " +
        std::to_string(good.size() - 2) + ", 2 bytes before the end of this chunk"}},
      // wrong types: other formats under a .png name (a wrong signature)
      {"jpeg",
       std::string("\xff\xd8\xff\xe0\0\x10JFIF\0", 11) + noise,
       {"@: byte 0: signature: not a PNG file (bad signature)"}},
      {"gif", "GIF89a" + noise, {"@: byte 0: signature: not a PNG file"}},
      {"text", "width,height\n40,30\n", {"@: byte 0: signature: not a PNG file"}},
      {"signature_one_bit_off",
       std::string("\x89PNG\r\n\x1a\x0b", 8) + good.substr(8),
       {"@: byte 0: signature: not a PNG file"}},
      {"bad_colour_type", kSig + ihdr(4, 4, 8, 5) + iend, {"@: byte 8: chunk 'IHDR': ", "color type"}},
      {"bad_bit_depth", kSig + ihdr(4, 4, 7, 2) + iend, {"@: byte 8: chunk 'IHDR': ", "bit depth"}},
      // bad CRCs: in the header, and in the image data of an otherwise valid file
      {"bad_crc", kSig + ihdr(4, 4).substr(0, 21) + "XXXX" + iend, {"@: byte 8: chunk 'IHDR': ", "CRC error"}},
      {"bad_idat_crc", bad_idat_crc, {"@: byte 33: chunk 'IDAT': ", "CRC error"}},
      // negative and zero sizes (IHDR fields are unsigned 31-bit), and absurd ones
      {"width_zero", kSig + ihdr(0, 4) + iend, {"@: byte 8: chunk 'IHDR': ", "Image width is zero"}},
      {"height_negative", kSig + ihdr(4, 0x80000000u) + iend, {"@: byte 8: chunk 'IHDR': ", "out of range"}},
      {"width_1e7", kSig + ihdr(10000000, 1) + iend, {"@: byte 8: chunk 'IHDR': ", "width exceeds user limit"}},
      // huge declared sizes: a chunk claiming more data than a PNG chunk may hold, more than the file
      // holds, or more than libpng keeps in memory for an ancillary chunk; and a header claiming
      // far more pixels than the file can hold
      {"chunk_length_beyond_31_bits",
       head + be32(0xfffffff0u) + "IDAT" + noise,
       {"@: byte 33: chunk 'IDAT': ", "out of range"}},
      {"chunk_length_2gb", head + be32(0x7ffffff0u) + "tEXt" + noise, {"@: byte 33: chunk 'tEXt': "}},
      {"idat_length_beyond_file", head + be32(0x10000000u) + "IDAT" + noise, {"@: byte 33: chunk 'IDAT': "}},
      {"too_large_decoded",
       kSig + ihdr(16000, 16000, 8, 2) + chunk("IDAT", "x") + iend,
       {"@: byte 8: chunk 'IHDR': PNG too large", "512 MiB"}},
      {"decompression_bomb",
       kSig + ihdr(10000, 10000, 8, 0) + chunk("IDAT", noise.substr(0, 50)) + iend,
       {"@: byte 8: chunk 'IHDR': ", "claims 10000x10000 pixels", "more than deflate can expand",
        "decompression bomb"}},
      // binary garbage after a valid signature and header, including NUL bytes
      {"garbage_after_signature", kSig + noise, {"@: byte 8: chunk '", "': "}},
      {"garbage_idat", kSig + ihdr(40, 30) + chunk("IDAT", noise) + iend, {"@: byte 33: chunk 'IDAT': "}},
      {"nul_chunks", head + std::string(64, '\0'), {"@: byte 33: chunk '????': "}},
      // an empty file
      {"empty", "", {"@: byte 0: signature: empty file, not a PNG file"}},
  };
  test::expect_all_refused(cases, dir(), ".png", load);
  // The valid file itself decodes.
  const std::string path = test::put(dir() + "/valid_again.png", good);
  EXPECT_EQ(read_png(path).width, 40);
}

// A 1 GB file (sparse: a valid start, then NUL bytes) is refused at the first bad chunk, quickly.
TEST(PngBadInput, OneGigabyteFileStopsEarly) {
  test::expect_1gb_file_refused(dir() + "/sparse_1gb.png", kSig + ihdr(40, 30), load, {"@: byte 33: chunk '????': "});
}

}  // namespace
}  // namespace gs::render
