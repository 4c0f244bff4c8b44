// SPDX-License-Identifier: MIT
// SerialPort: a raw POSIX termios serial line that reads and writes ASCII lines with timeouts.
//
// Why it exists: the light rig is an Arduino on a USB serial port, and the tests run the same
// code against pseudo-terminals (the fake firmware, simavr's bridge), which libserialport cannot
// open. So this is plain termios: raw 8N1 at 115200 baud, no flow control, CLOCAL, non-blocking
// with poll() for every wait. The port is opened exclusively: TIOCEXCL (other opens fail with
// EBUSY, except for root) and flock(LOCK_EX | LOCK_NB) (which also holds against root).
// An unplugged USB port shows as EIO, POLLHUP/POLLERR or end-of-file; all are reported as
// ReadStatus::kClosed / a false write, and the caller reconnects.
#pragma once

#include <string>
#include <string_view>

namespace gs::hardware {

class SerialPort {
 public:
  /// Longest line kept; longer lines are dropped whole (counted in dropped_lines()).
  static constexpr std::size_t kMaxLine = 256;

  /// Opens and configures `path`. Throws gs::Error with a message that names the port and the
  /// cause: it does not exist, permission, in use by another process, not a terminal.
  explicit SerialPort(const std::string& path, int baud = 115200);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  enum class ReadStatus { kLine, kTimeout, kClosed };
  /// Reads one line (without CR/LF) within `timeout_s` (0 = only what is already buffered).
  ReadStatus read_line(std::string& line, double timeout_s);
  /// Writes `line` plus LF, waiting at most `timeout_s` for room. False when the port is gone or
  /// the write timed out.
  bool write_line(std::string_view line, double timeout_s = 0.5);

  const std::string& path() const { return path_; }
  int fd() const { return fd_; }
  long dropped_lines() const { return dropped_lines_; }

 private:
  bool pop_line(std::string& line);

  std::string path_;
  int fd_ = -1;
  std::string buf_;
  bool overflow_ = false;
  long dropped_lines_ = 0;
};

}  // namespace gs::hardware
