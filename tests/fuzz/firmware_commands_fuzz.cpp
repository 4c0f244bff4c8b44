// SPDX-License-Identifier: MIT
// The firmware's command-line parser (hardware/firmware/protocol.c, the same C file avr-gcc
// builds into the sketch) compiled for the host: the input is the byte stream the board receives
// on its serial port, fed byte by byte through gsl_linebuf as lights.c does, each line parsed
// and answered; the whole input also goes through gsl_parse_line() at once (it must never read
// past len: the buffer is exactly the input, so ASan sees any overread).
// Properties: every reply fits GSL_MAX_REPLY, ends in one LF and is the reply the host expects
// (LightRig's "OK <mask> <seq>", "PONG <seq>", "STATE <mask>", "ERR ..."); the mask changes only
// on a valid L; lines never exceed GSL_MAX_LINE.
#include <cstring>
#include <memory>
#include <string>

#include "hardware/firmware/protocol.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {
namespace {

void answer(const char* line, std::size_t len, std::uint8_t& mask) {
  // An exact-size copy, so that reading past len is a heap overflow.
  std::unique_ptr<char[]> copy(new char[len ? len : 1]);
  if (len) std::memcpy(copy.get(), line, len);
  gsl_command cmd;
  const int ok = gsl_parse_line(copy.get(), len, &cmd);
  GS_FUZZ_CHECK((ok == 1) == (cmd.kind != GSL_CMD_INVALID), "the result matches the kind");
  GS_FUZZ_CHECK(ok == 1 || cmd.error != nullptr, "an invalid command says why");
  char reply[GSL_MAX_REPLY];
  const std::uint8_t before = mask;
  const std::size_t n = gsl_respond(&cmd, &mask, reply, sizeof reply);
  GS_FUZZ_CHECK(n > 0 && n < sizeof reply && std::strlen(reply) == n, "the reply fits");
  GS_FUZZ_CHECK(reply[n - 1] == '\n' && std::memchr(reply, '\n', n - 1) == nullptr, "one LF, at the end");
  const std::string r(reply, n - 1);
  switch (cmd.kind) {
    case GSL_CMD_LIGHTS:
      GS_FUZZ_CHECK(mask == cmd.mask, "L sets the mask");
      GS_FUZZ_CHECK(r == "OK " + std::to_string(cmd.mask) + " " + std::to_string(cmd.seq), "OK <mask> <seq>");
      break;
    case GSL_CMD_PING:
      GS_FUZZ_CHECK(mask == before && r == "PONG " + std::to_string(cmd.seq), "PONG <seq>");
      break;
    case GSL_CMD_QUERY:
      GS_FUZZ_CHECK(mask == before && r == "STATE " + std::to_string(mask), "STATE <mask>");
      break;
    case GSL_CMD_INVALID:
      GS_FUZZ_CHECK(mask == before && r.rfind("ERR ", 0) == 0, "ERR <reason>");
      break;
  }
}

}  // namespace

int firmware_commands(const std::uint8_t* data, std::size_t size) {
  const char* s = reinterpret_cast<const char*>(data);
  std::uint8_t mask = 0;
  answer(s, size, mask);

  gsl_linebuf lb;
  gsl_linebuf_init(&lb);
  mask = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const gsl_feed_result r = gsl_linebuf_feed(&lb, s[i]);
    GS_FUZZ_CHECK(lb.len <= GSL_MAX_LINE + 1, "the line buffer stays bounded");
    if (r == GSL_FEED_LINE) {
      GS_FUZZ_CHECK(lb.len <= GSL_MAX_LINE, "an accepted line is at most GSL_MAX_LINE bytes");
      GS_FUZZ_CHECK(lb.buf[lb.len] == '\0', "NUL-terminated line");
      answer(lb.buf, lb.len, mask);
    } else if (r == GSL_FEED_TOO_LONG) {
      char reply[GSL_MAX_REPLY];
      gsl_command cmd{GSL_CMD_INVALID, 0, 0, "line too long"};
      const std::size_t n = gsl_respond(&cmd, &mask, reply, sizeof reply);
      GS_FUZZ_CHECK(n > 0 && n < sizeof reply && reply[n - 1] == '\n', "the overflow reply fits");
    }
  }
  char buf[GSL_MAX_REPLY];
  GS_FUZZ_CHECK(gsl_format_ready(buf, sizeof buf) < sizeof buf, "READY fits");
  GS_FUZZ_CHECK(gsl_format_timeout(buf, sizeof buf) < sizeof buf, "TIMEOUT fits");
  return 0;
}

}  // namespace gs::fuzz
