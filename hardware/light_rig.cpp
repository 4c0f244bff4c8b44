// SPDX-License-Identifier: MIT
#include "hardware/light_rig.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "hardware/firmware/protocol.h"
#include "hardware/light_mask.h"
#include "hardware/serial_port.h"

namespace gs::hardware {
namespace {

using Clock = std::chrono::steady_clock;

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// A received line for an error message: control and non-ASCII bytes as \xNN, at most 60 bytes.
std::string printable(const std::string& line) {
  std::string o;
  for (std::size_t i = 0; i < line.size() && o.size() < 60; ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c < 0x20 || c >= 0x7f) {
      static const char* hex = "0123456789abcdef";
      o += "\\x";
      o += hex[c >> 4];
      o += hex[c & 15];
    } else {
      o += char(c);
    }
  }
  return o + (line.size() > 60 ? "..." : "");
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

const char* to_string(RigEvent::Kind k) {
  switch (k) {
    case RigEvent::Kind::kSent:
      return "sent";
    case RigEvent::Kind::kReceived:
      return "received";
    case RigEvent::Kind::kAckTimeout:
      return "ack_timeout";
    case RigEvent::Kind::kDisconnected:
      return "disconnected";
    case RigEvent::Kind::kConnected:
      return "connected";
    case RigEvent::Kind::kError:
      return "error";
  }
  return "?";
}

LightRig::LightRig(std::string port, LightRigOptions options)
    : path_(std::move(port)), opt_(std::move(options)), t0_(Clock::now()) {
  if (opt_.keepalive_period_s > 0.2) throw gs::Error("light rig: keep-alive period must be at most 0.2 s");
  {
    std::lock_guard<std::mutex> lk(io_);
    open_and_sync(opt_.ready_wait_s);
  }
  if (opt_.keepalive_period_s > 0) keepalive_ = std::thread([this] { keepalive_loop(); });
}

LightRig::~LightRig() { close(); }

double LightRig::now() const { return opt_.clock_s ? opt_.clock_s() : seconds_since(t0_); }

void LightRig::emit(RigEvent::Kind kind, std::string text) {
  if (opt_.on_event) opt_.on_event(RigEvent{now(), kind, std::move(text)});
}

std::string LightRig::ready_line() const {
  std::lock_guard<std::mutex> lk(io_);
  return ready_line_;
}

RigStats LightRig::stats() const {
  std::lock_guard<std::mutex> lk(io_);
  return stats_;
}

void LightRig::open_and_sync(double ready_wait_s) {
  port_.reset();
  port_ = std::make_unique<SerialPort>(path_, opt_.baud);
  ready_line_.clear();
  last_stray_.clear();
  lockstep_ = false;  // until a READY line says so
  // An Uno resets when the port opens and says READY once its bootloader is done.
  const auto t_open = Clock::now();
  bool synced = false;
  while (!synced) {
    const double left = ready_wait_s - seconds_since(t_open);
    if (left <= 0) break;
    std::string line;
    auto st = port_->read_line(line, left);
    if (st == SerialPort::ReadStatus::kTimeout) break;
    if (st == SerialPort::ReadStatus::kClosed) {
      port_.reset();
      throw gs::Error("serial port '" + path_ + "': closed while waiting for the firmware's READY");
    }
    emit(RigEvent::Kind::kReceived, line);
    if (starts_with(line, GSL_READY_PREFIX)) {
      ready_line_ = line;
      synced = true;
      lockstep_ = line.size() > 9 && line.compare(line.size() - 9, 9, " lockstep") == 0;
    } else {
      last_stray_ = line;
    }
  }
  if (!synced) {  // a board that did not reset (or a pseudo-terminal): ping it
    for (int attempt = 0; attempt <= opt_.retries && !synced; ++attempt) {
      const std::uint32_t seq = ++seq_;
      auto r = transact_once(
          "P " + std::to_string(seq), seq,
          [](const std::string& l, std::uint32_t s) { return l == "PONG " + std::to_string(s); }, nullptr);
      if (r == Result::kOk) synced = true;
      else if (r == Result::kLost) break;
    }
  }
  if (!synced) {
    port_.reset();
    throw gs::Error(
        "serial port '" + path_ + "': the light firmware does not answer (no READY within " +
        std::to_string(ready_wait_s).substr(0, 4) + " s, no PONG to " + std::to_string(opt_.retries + 1) + " pings)" +
        (last_stray_.empty() ? std::string() : "; the last line it sent: '" + printable(last_stray_) + "'"));
  }
  connected_ = true;
  need_restore_ = false;
  last_ack_ = Clock::now();
  emit(RigEvent::Kind::kConnected, ready_line_.empty() ? std::string("PONG") : ready_line_);
}

LightRig::Result LightRig::transact_once(const std::string& cmd, std::uint32_t seq, const Match& match,
                                         std::string* reply) {
  if (!port_) return Result::kLost;
  if (!port_->write_line(cmd)) return Result::kLost;
  emit(RigEvent::Kind::kSent, cmd);
  const auto t_sent = Clock::now();
  for (;;) {
    const double ack_s = lockstep_ ? std::max(opt_.ack_timeout_s, kLockstepAckTimeout_s) : opt_.ack_timeout_s;
    const double left = ack_s - seconds_since(t_sent);
    std::string line;
    auto st = left > 0 ? port_->read_line(line, left) : SerialPort::ReadStatus::kTimeout;
    if (st == SerialPort::ReadStatus::kClosed) return Result::kLost;
    if (st == SerialPort::ReadStatus::kTimeout) {
      emit(RigEvent::Kind::kAckTimeout, cmd);
      return Result::kFailed;
    }
    emit(RigEvent::Kind::kReceived, line);
    if (match(line, seq)) {
      if (reply) *reply = line;
      return Result::kOk;
    }
    if (starts_with(line, GSL_READY_PREFIX)) {  // the firmware reset (watchdog, brown-out)
      ready_line_ = line;
      need_restore_ = true;
      ++stats_.unsolicited;
    } else if (line == "TIMEOUT") {  // it switched the lights off: we were too slow
      need_restore_ = true;
      ++stats_.unsolicited;
    } else if (starts_with(line, "ERR")) {
      last_stray_ = line;
      return Result::kFailed;  // our line arrived garbled: send it again
    } else {
      last_stray_ = line;
      ++stats_.unsolicited;  // a late acknowledgement of an earlier attempt
    }
  }
}

LightRig::Result LightRig::transact_retrying(const Make& make, const Match& match, std::string* reply) {
  for (int attempt = 0; attempt <= opt_.retries; ++attempt) {
    if (attempt > 0) ++stats_.retries;
    const std::uint32_t seq = ++seq_;
    auto r = transact_once(make(seq), seq, match, reply);
    if (r != Result::kFailed) return r;
  }
  return Result::kFailed;
}

bool LightRig::restore_mask() {
  const std::uint8_t m = mask_.load();
  auto r = transact_retrying(
      [m](std::uint32_t s) { return "L " + std::to_string(m) + " " + std::to_string(s); },
      [m](const std::string& l, std::uint32_t s) { return l == "OK " + std::to_string(m) + " " + std::to_string(s); },
      nullptr);
  if (r == Result::kOk) {
    need_restore_ = false;
    last_ack_ = Clock::now();
  }
  return r == Result::kOk;
}

bool LightRig::answers_ping() {
  const std::uint32_t seq = ++seq_;
  return transact_once(
             "P " + std::to_string(seq), seq,
             [](const std::string& l, std::uint32_t s) { return l == "PONG " + std::to_string(s); },
             nullptr) == Result::kOk;
}

void LightRig::mark_lost(const std::string& why) {
  port_.reset();
  if (connected_.exchange(false)) emit(RigEvent::Kind::kDisconnected, why);
}

bool LightRig::reconnect(double timeout_s) {
  const auto t_start = Clock::now();
  for (;;) {
    if (stop_.load() && closed_.load()) return false;
    try {
      // A caller that is waiting gets at most its remaining time; the keep-alive thread
      // (timeout 0) waits the full READY time, because an Uno that was re-plugged needs it.
      const double left = timeout_s - seconds_since(t_start);
      open_and_sync(timeout_s > 0 ? std::min(opt_.ready_wait_s, std::max(0.0, left)) : opt_.ready_wait_s);
      if (restore_mask()) {
        ++stats_.reconnects;
        return true;
      }
      mark_lost("no acknowledgement of the restored mask");
    } catch (const gs::Error&) {
      connected_ = false;
    }
    if (seconds_since(t_start) + opt_.reconnect_interval_s > timeout_s) return false;
    std::this_thread::sleep_for(std::chrono::duration<double>(opt_.reconnect_interval_s));
  }
}

void LightRig::command(char what, const Make& make, const Match& match, std::string* reply, bool keepalive) {
  if (closed_.load()) throw gs::Error("light rig on '" + path_ + "': already closed");
  for (int round = 0; round < 2; ++round) {
    if (!port_ && !reconnect(opt_.reconnect_timeout_s)) break;
    auto r = transact_retrying(make, match, reply);
    if (r == Result::kFailed && what == 'L' && answers_ping()) {
      // In sync (it answers pings) yet no OK: one more attempt, then it refuses L. Re-opening
      // would only repeat this for reconnect_timeout_s, so fail now, naming the port.
      const std::uint32_t seq = ++seq_;
      r = transact_once(make(seq), seq, match, reply);
      if (r == Result::kFailed) {
        refuses_l_ = true;
        const std::string msg =
            "light rig on '" + path_ +
            "': the firmware answers pings (PONG) but does not acknowledge light commands (no "
            "OK to 'L' after " +
            std::to_string(opt_.retries + 2) + " attempts): not the globalswarm-lights firmware, or a damaged one" +
            (last_stray_.empty() ? std::string() : "; the last line it sent: '" + printable(last_stray_) + "'");
        emit(RigEvent::Kind::kError, msg);
        throw gs::Error(msg);
      }
    }
    if (r == Result::kOk) {
      last_ack_ = Clock::now();
      ++stats_.commands;
      if (keepalive) ++stats_.keepalives;
      if (what == 'L') {
        need_restore_ = false;
        refuses_l_ = false;
      } else if (need_restore_) {
        restore_mask();
      }
      return;
    }
    mark_lost(r == Result::kLost ? "port closed (unplugged?)"
                                 : "no acknowledgement after " + std::to_string(opt_.retries + 1) + " attempts");
    // An L is restored by the reconnect itself (mask_ already holds it).
    if (!reconnect(opt_.reconnect_timeout_s)) break;
    if (what == 'L') {
      ++stats_.commands;
      return;
    }
  }
  const std::string msg = "light rig on '" + path_ + "': lost, and it did not come back within " +
                          std::to_string(opt_.reconnect_timeout_s).substr(0, 4) + " s";
  emit(RigEvent::Kind::kError, msg);
  throw gs::Error(msg);
}

void LightRig::set_mask(std::uint8_t m) {
  std::lock_guard<std::mutex> lk(io_);
  mask_ = m;
  command(
      'L', [m](std::uint32_t s) { return "L " + std::to_string(m) + " " + std::to_string(s); },
      [m](const std::string& l, std::uint32_t s) { return l == "OK " + std::to_string(m) + " " + std::to_string(s); },
      nullptr, false);
}

std::uint8_t LightRig::query() {
  std::lock_guard<std::mutex> lk(io_);
  std::string reply;
  command(
      'Q', [](std::uint32_t) { return std::string("Q"); },
      [](const std::string& l, std::uint32_t) { return starts_with(l, "STATE "); }, &reply, false);
  try {
    return parse_mask_value(reply.substr(6));
  } catch (const gs::Error& e) {
    throw gs::Error("light rig on '" + path_ + "': bad reply '" + printable(reply) + "': field 'mask': " + e.what());
  }
}

void LightRig::ping() {
  std::lock_guard<std::mutex> lk(io_);
  command(
      'P', [](std::uint32_t s) { return "P " + std::to_string(s); },
      [](const std::string& l, std::uint32_t s) { return l == "PONG " + std::to_string(s); }, nullptr, false);
}

void LightRig::keepalive_loop() {
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt_.keepalive_period_s));
  Clock::time_point due;
  {
    std::lock_guard<std::mutex> lk(io_);
    due = last_ack_ + period;
  }
  for (;;) {
    {
      std::unique_lock<std::mutex> wl(wake_mu_);
      if (wake_.wait_until(wl, due, [this] { return stop_.load(); })) return;
    }
    std::lock_guard<std::mutex> lk(io_);
    if (stop_.load()) return;
    if (Clock::now() < last_ack_ + period) {
      due = last_ack_ + period;
      continue;
    }
    if (refuses_l_) {
      // The board answers pings but refuses L (see command()): re-sending would only hold the
      // callers off the port. The next set_mask() tries again and reports it.
    } else if (lockstep_ && port_) {
      // A lock-step board has no silence timeout to feed, and would take this for an answer.
    } else if (!port_) {
      // Lost earlier and not back yet: one attempt per period, without blocking callers long.
      reconnect(0);
    } else {
      const std::uint8_t m = mask_.load();
      auto r = transact_retrying([m](std::uint32_t s) { return "L " + std::to_string(m) + " " + std::to_string(s); },
                                 [m](const std::string& l, std::uint32_t s) {
                                   return l == "OK " + std::to_string(m) + " " + std::to_string(s);
                                 },
                                 nullptr);
      if (r == Result::kOk) {
        last_ack_ = Clock::now();
        need_restore_ = false;
        ++stats_.keepalives;
      } else if (r == Result::kFailed && answers_ping()) {
        refuses_l_ = true;  // in sync but no OK: not a lost port (see command())
        emit(RigEvent::Kind::kError, "keep-alive: the firmware answers pings but does not acknowledge 'L'");
      } else {
        mark_lost(r == Result::kLost ? "port closed (unplugged?)" : "keep-alive not acknowledged");
        reconnect(0);
      }
    }
    due = port_ && !refuses_l_ && !lockstep_ ? last_ack_ + period : Clock::now() + period;
  }
}

void LightRig::stop_keepalive() {
  {
    std::lock_guard<std::mutex> wl(wake_mu_);
    stop_ = true;
  }
  wake_.notify_all();
  if (keepalive_.joinable()) keepalive_.join();
}

void LightRig::close() noexcept {
  if (closed_.exchange(true)) return;
  stop_keepalive();
  std::lock_guard<std::mutex> lk(io_);
  if (port_ && opt_.lights_off_on_close) {
    mask_ = 0;
    try {
      if (refuses_l_) {  // one try only: it has not acknowledged an L so far
        const std::uint32_t seq = ++seq_;
        transact_once(
            "L 0 " + std::to_string(seq), seq,
            [](const std::string& l, std::uint32_t s) { return l == "OK 0 " + std::to_string(s); }, nullptr);
      } else {
        restore_mask();  // L 0, with retries
      }
    } catch (...) {
    }
  }
  port_.reset();
  connected_ = false;
}

void LightRig::abandon() noexcept {
  if (closed_.exchange(true)) return;
  stop_keepalive();
  std::lock_guard<std::mutex> lk(io_);
  port_.reset();
  connected_ = false;
}

}  // namespace gs::hardware
