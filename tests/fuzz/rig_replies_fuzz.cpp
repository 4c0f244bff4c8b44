// SPDX-License-Identifier: MIT
// The light firmware's replies as the host reads them: the input is what a board sends, written
// to the master side of a pseudo-terminal; the host's SerialPort (hardware/serial_port.h, the one
// LightRig reads through) assembles it into lines, and each line is interpreted as LightRig does:
// READY / TIMEOUT / ERR / OK / PONG, and `STATE <mask>` through parse_mask_value().
// Properties: no line holds an LF or exceeds SerialPort::kMaxLine; a STATE mask is a byte or a
// gs::Error; every byte sent is read back (the input ends with a numbered end marker).
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/error.h"
#include "hardware/firmware/protocol.h"
#include "hardware/light_mask.h"
#include "hardware/serial_port.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {
namespace {

struct Pty {
  int master = -1;
  std::unique_ptr<hardware::SerialPort> port;
  unsigned long long n = 0;
  Pty() {
    int slave = -1;
    char name[256] = {};
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("fuzz: openpty failed");
    port = std::make_unique<hardware::SerialPort>(name, 115200);
    ::close(slave);  // the port holds its own descriptor
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  }
};

bool starts_with(const std::string& s, std::string_view p) { return s.compare(0, p.size(), p) == 0; }

void interpret(const std::string& line) {
  GS_FUZZ_CHECK(line.find('\n') == std::string::npos, "a line holds no LF");
  GS_FUZZ_CHECK(line.size() <= hardware::SerialPort::kMaxLine, "a line is at most kMaxLine bytes");
  if (starts_with(line, "STATE ")) {
    try {
      const unsigned m = hardware::parse_mask_value(line.substr(6));
      GS_FUZZ_CHECK(m <= 255, "a mask is a byte");
    } catch (const gs::Error&) {
    }
  } else if (starts_with(line, GSL_READY_PREFIX) || line == "TIMEOUT" || starts_with(line, "ERR")) {
    // resynchronisation lines: LightRig only compares them
  }
}

}  // namespace

int rig_replies(const std::uint8_t* data, std::size_t size) {
  static Pty pty;
  const std::string marker = "GSFUZZ-END " + std::to_string(++pty.n);
  std::string out(as_text(data, size));
  out += "\n" + marker + "\n";  // ends a partial line, then a line that must come back whole
  std::size_t sent = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (;;) {
    while (sent < out.size()) {
      const ssize_t w = ::write(pty.master, out.data() + sent, out.size() - sent);
      if (w <= 0) break;  // the terminal's buffer is full: read first
      sent += std::size_t(w);
    }
    char echo[512];
    while (::read(pty.master, echo, sizeof echo) > 0) {
    }  // discard anything the terminal echoes
    std::string line;
    const auto st = pty.port->read_line(line, 0.01);
    GS_FUZZ_CHECK(st != hardware::SerialPort::ReadStatus::kClosed, "the port stays open");
    if (st == hardware::SerialPort::ReadStatus::kLine) {
      if (line == marker) break;
      interpret(line);
    }
    GS_FUZZ_CHECK(std::chrono::steady_clock::now() < deadline, "the end marker came back within 5 s");
  }
  GS_FUZZ_CHECK(sent == out.size(), "everything was sent");
  return 0;
}

}  // namespace gs::fuzz
