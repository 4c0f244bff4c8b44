// SPDX-License-Identifier: MIT
#include "hardware/tracker_fifo.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "core/error.h"

namespace gs::hardware {
namespace {

// write() that reports a vanished reader as EPIPE without a SIGPIPE reaching the process: the
// signal is blocked in this thread for the call and a pending one is consumed.
ssize_t write_no_sigpipe(int fd, const char* data, std::size_t n) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  sigset_t pending;
  sigpending(&pending);
  const bool already_pending = sigismember(&pending, SIGPIPE) == 1;
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  const ssize_t w = ::write(fd, data, n);
  const int err = errno;
  if (w < 0 && err == EPIPE && !already_pending) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  errno = err;
  return w;
}

}  // namespace

TrackerFifo::TrackerFifo(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw gs::Error("tracker FIFO: empty path");
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0) {
    if (!S_ISFIFO(st.st_mode)) throw gs::Error("tracker FIFO '" + path_ + "': exists and is not a FIFO");
  } else if (::mkfifo(path_.c_str(), 0600) == 0) {
    created_ = true;
  } else {
    throw gs::Error("tracker FIFO '" + path_ + "': cannot make it: " + std::strerror(errno));
  }
}

TrackerFifo::~TrackerFifo() {
  flush(0.2);
  drop_reader();
  if (created_) ::unlink(path_.c_str());
}

void TrackerFifo::drop_reader() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  pending_.clear();
}

void TrackerFifo::poll_accept() {
  if (fd_ >= 0) return;
  // O_WRONLY | O_NONBLOCK fails with ENXIO while no reader has the FIFO open: never blocks.
  fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
}

bool TrackerFifo::send_pending() {
  while (!pending_.empty()) {
    const ssize_t n = write_no_sigpipe(fd_, pending_.data(), pending_.size());
    if (n > 0) {
      pending_.erase(0, std::size_t(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && errno == EAGAIN) {
      return true;
    } else {
      return false;  // EPIPE: the reader closed its end
    }
  }
  return true;
}

bool TrackerFifo::flush(double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (fd_ < 0 || pending_.empty()) return true;
    if (!send_pending()) {
      drop_reader();
      return true;
    }
    if (pending_.empty()) return true;
    const auto left = std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, std::max(1, int(left * 1000)));
  }
}

void TrackerFifo::publish(const TrackerFrame& frame) {
  poll_accept();
  if (fd_ < 0) return;
  bool alive = send_pending();  // the rest of an earlier frame first: no half lines
  if (alive && pending_.empty()) {
    pending_ = format_tracker_frame(frame);
    alive = send_pending();
  } else if (alive) {
    ++dropped_;
  }
  if (!alive) drop_reader();
}

}  // namespace gs::hardware
