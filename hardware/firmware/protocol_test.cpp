// SPDX-License-Identifier: MIT
// Host unit test of the firmware's line parser and reply formatting (the same C source the AVR runs).
#include "hardware/firmware/protocol.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace {

gsl_command parse(const std::string& s) {
  gsl_command c;
  gsl_parse_line(s.data(), s.size(), &c);
  return c;
}

std::string reply(const std::string& line, uint8_t& mask) {
  gsl_command c = parse(line);
  char out[GSL_MAX_REPLY];
  size_t n = gsl_respond(&c, &mask, out, sizeof out);
  EXPECT_EQ(n, std::strlen(out));
  return std::string(out, n);
}

TEST(Protocol, ParsesLightCommandsInDecimalAndHex) {
  gsl_command c = parse("L 5 1");
  EXPECT_EQ(c.kind, GSL_CMD_LIGHTS);
  EXPECT_EQ(c.mask, 5);
  EXPECT_EQ(c.seq, 1u);
  c = parse("L 0x05 77");
  EXPECT_EQ(c.kind, GSL_CMD_LIGHTS);
  EXPECT_EQ(c.mask, 5);
  EXPECT_EQ(c.seq, 77u);
  c = parse("L 0XfF 4294967295");
  EXPECT_EQ(c.mask, 255);
  EXPECT_EQ(c.seq, 4294967295u);
  c = parse("L  \t 007   12\r");  // extra blanks, leading zeros, CR
  EXPECT_EQ(c.kind, GSL_CMD_LIGHTS);
  EXPECT_EQ(c.mask, 7);
  EXPECT_EQ(c.seq, 12u);
  c = parse("  L 0x0 0");
  EXPECT_EQ(c.kind, GSL_CMD_LIGHTS);
  EXPECT_EQ(c.mask, 0);
}

TEST(Protocol, RejectsBadLinesWithAReason) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "empty line"},
      {"   ", "empty line"},
      {"L", "missing mask"},
      {"L 5", "missing seq"},
      {"L 256 1", "bad mask"},
      {"L 0x100 1", "bad mask"},
      {"L 0x 1", "bad mask"},
      {"L 0xg 1", "bad mask"},
      {"L +5 1", "bad mask"},
      {"L 5 -1", "bad seq"},
      {"L 5 4294967296", "bad seq"},
      {"L 5 99999999999", "bad seq"},
      {"L 5 1 2", "trailing characters"},
      {"P", "missing seq"},
      {"P x", "bad seq"},
      {"P 1 1", "trailing characters"},
      {"Q 0", "trailing characters"},
      {"LL 5 1", "unknown command"},
      {"x", "unknown command"},
      {"q", "unknown command"},
      {"L 5\x01 1", "bad character"},
      {"L 5 1\xff", "bad character"},
  };
  for (const auto& [line, why] : cases) {
    gsl_command c = parse(line);
    EXPECT_EQ(c.kind, GSL_CMD_INVALID) << line;
    ASSERT_NE(c.error, nullptr) << line;
    EXPECT_STREQ(c.error, why) << line;
  }
  // A NUL inside the line is a bad character, not an early end.
  const char with_nul[] = {'L', ' ', '5', '\0', ' ', '1'};
  gsl_command c;
  EXPECT_EQ(gsl_parse_line(with_nul, sizeof with_nul, &c), 0);
  EXPECT_STREQ(c.error, "bad character");
}

TEST(Protocol, RepliesAndStateChanges) {
  uint8_t mask = 0;
  EXPECT_EQ(reply("L 0x81 3", mask), "OK 129 3\n");
  EXPECT_EQ(mask, 0x81);
  EXPECT_EQ(reply("Q", mask), "STATE 129\n");
  EXPECT_EQ(reply("P 4294967295", mask), "PONG 4294967295\n");
  EXPECT_EQ(reply("L 300 4", mask), "ERR bad mask\n");
  EXPECT_EQ(mask, 0x81);  // unchanged by an invalid command
  EXPECT_EQ(reply("L 0 5", mask), "OK 0 5\n");
  EXPECT_EQ(mask, 0);
  char out[GSL_MAX_REPLY];
  EXPECT_EQ(std::string(out, gsl_format_ready(out, sizeof out)), "READY globalswarm-lights " GSL_FIRMWARE_VERSION "\n");
  EXPECT_EQ(std::string(out, gsl_format_timeout(out, sizeof out)), "TIMEOUT\n");
}

TEST(Protocol, ReplyNeverOverrunsASmallBuffer) {
  uint8_t mask = 0;
  gsl_command c = parse("L 255 4294967295");
  char out[8];
  std::memset(out, 'z', sizeof out);
  size_t n = gsl_respond(&c, &mask, out, 6);
  EXPECT_EQ(n, 5u);
  EXPECT_EQ(std::string(out, n), "OK 25");
  EXPECT_EQ(out[5], '\0');
  EXPECT_EQ(out[6], 'z');
}

TEST(LineBuffer, SplitsLinesAndBoundsTheirLength) {
  gsl_linebuf lb;
  gsl_linebuf_init(&lb);
  std::string in = "L 1 2\r\nP 3\n";
  std::vector<std::string> lines;
  for (char ch : in)
    if (gsl_linebuf_feed(&lb, ch) == GSL_FEED_LINE) lines.emplace_back(lb.buf, lb.len);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "L 1 2");
  EXPECT_EQ(lines[1], "P 3");

  // Exactly GSL_MAX_LINE characters (with or without CR) fit; one more is too long.
  for (const char* end : {"\n", "\r\n"}) {
    std::string ok = std::string(GSL_MAX_LINE, 'a') + end;
    gsl_feed_result r = GSL_FEED_MORE;
    for (char ch : ok) r = gsl_linebuf_feed(&lb, ch);
    EXPECT_EQ(r, GSL_FEED_LINE);
    EXPECT_EQ(lb.len, GSL_MAX_LINE);
    std::string bad = std::string(GSL_MAX_LINE + 1, 'a') + end;
    for (char ch : bad) r = gsl_linebuf_feed(&lb, ch);
    EXPECT_EQ(r, GSL_FEED_TOO_LONG);
  }
  // A 10 kB line is one error, and the next line is whole again.
  gsl_feed_result r = GSL_FEED_MORE;
  int too_long = 0;
  for (int i = 0; i < 10000; ++i) r = gsl_linebuf_feed(&lb, 'x');
  EXPECT_EQ(r, GSL_FEED_MORE);
  if (gsl_linebuf_feed(&lb, '\n') == GSL_FEED_TOO_LONG) ++too_long;
  EXPECT_EQ(too_long, 1);
  for (char ch : std::string("Q\n")) r = gsl_linebuf_feed(&lb, ch);
  EXPECT_EQ(r, GSL_FEED_LINE);
  EXPECT_EQ(std::string(lb.buf, lb.len), "Q");
}

}  // namespace
