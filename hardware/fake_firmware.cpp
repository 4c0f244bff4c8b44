// SPDX-License-Identifier: MIT
#include "hardware/fake_firmware.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.h"
#include "hardware/firmware/protocol.h"

namespace gs::hardware {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

FakeFirmware::FakeFirmware(FakeFirmwareOptions options) : opt_(std::move(options)), t0_(Clock::now()) {
  {
    std::lock_guard<std::mutex> lk(mu_);
    open_pty();
  }
  thread_ = std::thread([this] { run(); });
}

FakeFirmware::~FakeFirmware() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lk(mu_);
  close_pty();
}

double FakeFirmware::now() const { return opt_.clock_s ? opt_.clock_s() : since(t0_); }

std::string FakeFirmware::path() const {
  std::lock_guard<std::mutex> lk(mu_);
  return opt_.link_path.empty() ? slave_name_ : opt_.link_path;
}

void FakeFirmware::open_pty() {
  int m = -1, s = -1;
  char name[128] = {0};
  if (::openpty(&m, &s, name, nullptr, nullptr) != 0)
    throw gs::Error(std::string("fake firmware: openpty: ") + std::strerror(errno));
  termios t{};
  ::tcgetattr(s, &t);
  ::cfmakeraw(&t);  // no echo, no line editing: the host sees exactly what the firmware writes
  ::tcsetattr(s, TCSANOW, &t);
  ::close(s);  // the host's open of the slave is what we watch for (POLLHUP goes away)
  ::fcntl(m, F_SETFL, ::fcntl(m, F_GETFL) | O_NONBLOCK);
  ::fcntl(m, F_SETFD, FD_CLOEXEC);
  master_ = m;
  slave_name_ = name;
  ++generation_;
  if (!opt_.link_path.empty()) {
    const std::string tmp = opt_.link_path + ".tmp";
    ::unlink(tmp.c_str());
    if (::symlink(name, tmp.c_str()) != 0 || ::rename(tmp.c_str(), opt_.link_path.c_str()) != 0)
      throw gs::Error("fake firmware: cannot link '" + opt_.link_path + "': " + std::strerror(errno));
  }
}

void FakeFirmware::close_pty() {
  if (master_ >= 0) ::close(master_);
  master_ = -1;
  ++generation_;
  if (!opt_.link_path.empty()) ::unlink(opt_.link_path.c_str());
}

void FakeFirmware::vanish() {
  std::lock_guard<std::mutex> lk(mu_);
  close_pty();
  set_mask_locked(0);  // unpowered
}

void FakeFirmware::reappear() {
  std::lock_guard<std::mutex> lk(mu_);
  if (master_ < 0) open_pty();
}

std::vector<FakeFirmware::Change> FakeFirmware::mask_history() const {
  std::lock_guard<std::mutex> lk(mu_);
  return history_;
}

std::vector<std::string> FakeFirmware::received_lines() const {
  std::lock_guard<std::mutex> lk(mu_);
  return received_;
}

void FakeFirmware::set_mask_locked(std::uint8_t m) {
  if (m == mask_.load() && !history_.empty()) return;
  mask_ = m;
  const double t = now();
  history_.push_back(Change{t, m});
  if (opt_.on_mask) opt_.on_mask(t, m);
}

void FakeFirmware::write_locked(const char* s, std::size_t n) {
  if (master_ < 0) return;
  while (n > 0) {
    ssize_t w = ::write(master_, s, n);
    if (w > 0) {
      s += w;
      n -= std::size_t(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else {
      return;  // nobody reading and the buffer is full: lost, as on a real line
    }
  }
}

void FakeFirmware::run() {
  gsl_linebuf lb;
  gsl_linebuf_init(&lb);
  long gen = -1;
  bool host_open = false, ready_pending = false, timed_out = false;
  double boot_at = 0, last_valid = since(t0_);
  char out[GSL_MAX_REPLY];
  {
    std::lock_guard<std::mutex> lk(mu_);
    set_mask_locked(0);
  }
  while (!stop_.load()) {
    int fd;
    {
      std::lock_guard<std::mutex> lk(mu_);
      fd = master_;
      if (gen != generation_) {  // a new (or no) pty: a freshly powered board, nobody attached
        gen = generation_;
        host_open = false;
        ready_pending = false;
        gsl_linebuf_init(&lb);
      }
    }
    if (fd < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    pollfd p{fd, short(mute_.load() ? 0 : POLLIN), 0};
    ::poll(&p, 1, 2);
    std::unique_lock<std::mutex> lk(mu_);
    if (gen != generation_) continue;
    const double t = since(t0_);
    const bool hup = (p.revents & POLLHUP) && !(p.revents & POLLIN);
    if (hup) {
      host_open = false;
      host_open_ = false;
    } else if (!host_open) {
      pollfd q{fd, 0, 0};
      ::poll(&q, 1, 0);
      if (!(q.revents & POLLHUP)) {  // the host opened the slave
        host_open = true;
        host_open_ = true;
        ++opens_;
        if (opt_.reset_on_open) {
          ::tcflush(fd, TCIOFLUSH);
          set_mask_locked(0);
          gsl_linebuf_init(&lb);
          ready_pending = true;
          boot_at = t + opt_.boot_delay_s;
          last_valid = boot_at;
          timed_out = false;
        }
      }
    }
    if (reset_requested_.exchange(false)) {
      set_mask_locked(0);
      gsl_linebuf_init(&lb);
      ready_pending = true;
      boot_at = t + opt_.boot_delay_s;
      last_valid = boot_at;
      timed_out = false;
    }
    if (ready_pending && t >= boot_at) {
      ready_pending = false;
      std::string ready(out, gsl_format_ready(out, sizeof out));
      if (!opt_.ready_note.empty() && !ready.empty() && ready.back() == '\n')
        ready.insert(ready.size() - 1, " " + opt_.ready_note);
      write_locked(ready.data(), ready.size());
    }
    if ((p.revents & POLLIN) && !mute_.load()) {
      char buf[256];
      ssize_t n = ::read(fd, buf, sizeof buf);
      for (ssize_t i = 0; i < n && !ready_pending; ++i) {  // bytes during the boot are lost
        gsl_feed_result r = gsl_linebuf_feed(&lb, buf[i]);
        if (r == GSL_FEED_MORE) continue;
        gsl_command cmd;
        if (r == GSL_FEED_TOO_LONG) {
          cmd.kind = GSL_CMD_INVALID;
          cmd.error = "line too long";
          received_.emplace_back("<too long>");
        } else {
          gsl_parse_line(lb.buf, lb.len, &cmd);
          received_.emplace_back(lb.buf, lb.len);
        }
        if (cmd.kind == GSL_CMD_LIGHTS && ignore_lights_.load()) continue;
        std::uint8_t m = mask_.load();
        std::size_t len = gsl_respond(&cmd, &m, out, sizeof out);
        // The mask first, then the count: a lock-step rig that sees the count go up reads the new mask.
        if (cmd.kind == GSL_CMD_LIGHTS) set_mask_locked(m);
        if (cmd.kind == GSL_CMD_INVALID) {
          ++invalid_;
        } else {
          ++valid_;
          last_valid = since(t0_);
          timed_out = false;
        }
        if (drop_replies_.load() > 0) {
          --drop_replies_;
          continue;
        }
        if (long d = reply_delay_us_.load(); d > 0 || opt_.reply_delay_s > 0) {
          const long g = generation_;
          lk.unlock();
          std::this_thread::sleep_for(
              std::chrono::microseconds(d) +
              std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::duration<double>(opt_.reply_delay_s)));
          lk.lock();
          if (g != generation_) break;
        }
        write_locked(out, len);
      }
    }
    if (!timed_out && since(t0_) - last_valid >= opt_.timeout_s) {
      timed_out = true;
      set_mask_locked(0);
      write_locked(out, gsl_format_timeout(out, sizeof out));
      ++timeouts_;  // last: a test that sees the count must also see the lights off
    }
    if (hup || mute_.load()) {  // poll() returns at once on a hung-up pty: do not spin
      lk.unlock();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
}

}  // namespace gs::hardware
