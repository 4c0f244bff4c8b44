// SPDX-License-Identifier: MIT
#include "hardware/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "core/error.h"

namespace gs::hardware {
namespace {

speed_t baud_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    default:
      throw gs::Error("serial: unsupported baud rate " + std::to_string(baud));
  }
}

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : int(left);
}

}  // namespace

SerialPort::SerialPort(const std::string& path, int baud) : path_(path) {
  const speed_t speed = baud_constant(baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    std::string why = std::strerror(e);
    if (e == ENOENT) why = "no such port (is the board plugged in?)";
    else if (e == EACCES) why = "permission denied (add yourself to group dialout)";
    else if (e == EBUSY) why = "port in use by another process";
    throw gs::Error("serial port '" + path + "': " + why);
  }
  auto fail = [&](const std::string& why) {
    ::close(fd_);
    fd_ = -1;
    throw gs::Error("serial port '" + path + "': " + why);
  };
  if (!::isatty(fd_)) fail("not a serial port (not a terminal)");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    fail(errno == EWOULDBLOCK ? "port in use by another process (locked)" : std::strerror(errno));
  if (::ioctl(fd_, TIOCEXCL) != 0) fail(std::string("TIOCEXCL: ") + std::strerror(errno));
  termios t{};
  if (::tcgetattr(fd_, &t) != 0) fail(std::string("tcgetattr: ") + std::strerror(errno));
  ::cfmakeraw(&t);
  t.c_cflag &= ~tcflag_t(CSTOPB | PARENB | CRTSCTS | CSIZE);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~tcflag_t(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd_, TCSANOW, &t) != 0) fail(std::string("tcsetattr: ") + std::strerror(errno));
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) {
    // A pty's tty outlives our close while its master is open; without TIOCNXCL the exclusive
    // flag would stay and lock out the next (non-root) open, e.g. our own reconnect.
    ::ioctl(fd_, TIOCNXCL);
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

bool SerialPort::pop_line(std::string& line) {
  for (;;) {
    auto nl = buf_.find('\n');
    if (nl == std::string::npos) {
      if (buf_.size() > kMaxLine) {  // keep only the fact that this line is too long
        overflow_ = true;
        buf_.clear();
      }
      return false;
    }
    std::string l = buf_.substr(0, nl);
    buf_.erase(0, nl + 1);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (overflow_ || l.size() > kMaxLine) {
      overflow_ = false;
      ++dropped_lines_;
      continue;
    }
    line = std::move(l);
    return true;
  }
}

SerialPort::ReadStatus SerialPort::read_line(std::string& line, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s < 0 ? 0 : timeout_s));
  if (pop_line(line)) return ReadStatus::kLine;
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    int r = ::poll(&p, 1, remaining_ms(deadline));
    if (r < 0) {
      if (errno == EINTR) continue;
      return ReadStatus::kClosed;
    }
    if (r == 0) return ReadStatus::kTimeout;
    if (p.revents & POLLIN) {
      char tmp[512];
      ssize_t n = ::read(fd_, tmp, sizeof tmp);
      if (n > 0) {
        buf_.append(tmp, std::size_t(n));
        if (pop_line(line)) return ReadStatus::kLine;
        continue;
      }
      if (n == 0) return ReadStatus::kClosed;  // the other side hung up
      if (errno == EAGAIN || errno == EINTR) continue;
      return ReadStatus::kClosed;  // EIO: unplugged
    }
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return ReadStatus::kClosed;
  }
}

bool SerialPort::write_line(std::string_view line, double timeout_s) {
  std::string out(line);
  out.push_back('\n');
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  std::size_t done = 0;
  while (done < out.size()) {
    ssize_t n = ::write(fd_, out.data() + done, out.size() - done);
    if (n > 0) {
      done += std::size_t(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) {
      pollfd p{fd_, POLLOUT, 0};
      int r = ::poll(&p, 1, remaining_ms(deadline));
      if (r <= 0 || (p.revents & (POLLHUP | POLLERR | POLLNVAL))) return false;
      continue;
    }
    return false;  // EIO: unplugged
  }
  return true;
}

}  // namespace gs::hardware
