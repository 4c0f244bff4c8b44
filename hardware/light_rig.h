// SPDX-License-Identifier: MIT
// LightRig: the host side of the light rig's serial protocol (see firmware/protocol.h).
//
// Why it exists: a closed-loop run must be able to trust that the lights it asked for are on,
// that they stay on while it runs, and that they go off when it stops for any reason. So:
//  * every command is acknowledged: it is retried (with a fresh sequence number) when no
//    matching OK/PONG/STATE comes within ack_timeout_s, up to `retries` times;
//  * a keep-alive thread re-sends the current mask (`L <mask> <seq>`) whenever no command was
//    acknowledged for keepalive_period_s (default 0.1 s, well inside the firmware's 1 s
//    timeout); re-sending the mask rather than a ping also restores it after a firmware reset;
//  * on EIO, hang-up, end-of-file or repeated ack timeouts the port is closed and re-opened (the
//    same path; a USB device comes back under the same /dev/serial/by-id name) and the last
//    mask is restored; set_mask() and friends throw gs::Error when that fails within
//    reconnect_timeout_s, while the keep-alive thread keeps trying;
//  * after every open it waits up to ready_wait_s for `READY` (opening resets an Uno), and if
//    none comes it pings; an unsolicited READY or TIMEOUT later restores the mask at once;
//  * a board that answers `P` with `PONG` but never acknowledges `L` (another sketch, a damaged
//    firmware) is not a lost port: re-opening would not help, so set_mask() throws at once (after
//    its retries, one ping and one more `L`: about 0.6 s at the defaults) naming the port, and the
//    keep-alive stops sending until an `L` is acknowledged again;
//  * a board whose READY line ends in the token `lockstep` (the virtual rig's, virtual-rig
//    --lockstep: hardware/lockstep.h) holds its time until the host answers its camera frame,
//    and takes any command as that answer. Its driver sends no keep-alive there (a keep-alive
//    would answer a frame the host is still tracking, with the old mask) and waits up to
//    kLockstepAckTimeout_s for each acknowledgement (a retry would answer the next frame too);
//  * the destructor switches the lights off (best effort) - so do exceptions that unwind past
//    it; SignalGuard (signal_guard.h) turns SIGINT/SIGTERM into an orderly stop.
// Every line sent and received is reported, timestamped by options.clock_s, through
// options.on_event, so that a recorder can store them next to the tracker frames.
// All public methods are thread-safe (one command in flight, serialized by a mutex).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace gs::hardware {

class SerialPort;

struct RigEvent {
  enum class Kind {
    kSent,          // a line written to the port (text = the line)
    kReceived,      // a line read from the port
    kAckTimeout,    // no acknowledgement in time (text = the command)
    kDisconnected,  // the port went away or stopped answering (text = why)
    kConnected,     // opened and in sync with the firmware (text = READY line or "PONG")
    kError,         // a failure reported to the caller (text = message)
  };
  double t_s = 0;
  Kind kind = Kind::kSent;
  std::string text;
};

const char* to_string(RigEvent::Kind k);

struct LightRigOptions {
  double ready_wait_s = 3.0;         // wait for READY after open (an Uno resets when opened)
  double ack_timeout_s = 0.1;        // per attempt
  int retries = 3;                   // attempts after the first
  double keepalive_period_s = 0.1;   // <= 0.2 s; 0 disables the keep-alive thread (tests only)
  double reconnect_timeout_s = 5.0;  // how long a public call waits for a lost port to come back
  double reconnect_interval_s = 0.05;
  int baud = 115200;
  bool lights_off_on_close = true;  // destructor/close() sends L 0
  /// Clock for event timestamps, seconds; default: steady clock since construction.
  std::function<double()> clock_s;
  /// Receives every event; called with the rig's I/O lock held: keep it short, do not call back.
  std::function<void(const RigEvent&)> on_event;
};

struct RigStats {
  long commands = 0;     // commands acknowledged
  long retries = 0;      // attempts that were repeated
  long keepalives = 0;   // keep-alive commands acknowledged
  long reconnects = 0;   // successful re-opens after a loss
  long unsolicited = 0;  // READY / TIMEOUT / stray lines seen between commands
};

class LightRig {
 public:
  /// Opens `port` and syncs with the firmware; throws gs::Error (naming the port) when it does
  /// not exist or does not answer within ready_wait_s + the ping's retries.
  explicit LightRig(std::string port, LightRigOptions options = {});
  /// Switches the lights off (unless lights_off_on_close is false) and closes.
  ~LightRig();
  LightRig(const LightRig&) = delete;
  LightRig& operator=(const LightRig&) = delete;

  /// Sets the lights (bit 0 = N ... bit 7 = NW) and waits for the acknowledgement.
  void set_mask(std::uint8_t mask);
  void off() { set_mask(0); }
  /// Asks the firmware for its state (`Q` -> `STATE <mask>`).
  std::uint8_t query();
  /// Round trip `P <seq>` -> `PONG <seq>`.
  void ping();

  /// True when the firmware's READY line said `lockstep` (no keep-alive; see the header comment).
  bool lockstep() const { return lockstep_.load(); }
  /// The acknowledgement timeout per attempt on a lock-step board, s.
  static constexpr double kLockstepAckTimeout_s = 2.0;

  /// Last mask asked for (what is restored after a reconnect).
  std::uint8_t mask() const { return mask_.load(); }
  bool connected() const { return connected_.load(); }
  /// The firmware's READY line from the last open ("" when it was synced by a ping).
  std::string ready_line() const;
  RigStats stats() const;
  const std::string& port() const { return path_; }

  /// Switches the lights off and closes the port; idempotent. Throws nothing.
  void close() noexcept;
  /// Stops the keep-alive and closes the port WITHOUT switching the lights off: what a host
  /// that dies looks like to the firmware (tests of the firmware's own timeout).
  void abandon() noexcept;

 private:
  enum class Result { kOk, kFailed, kLost };
  using Make = std::function<std::string(std::uint32_t seq)>;
  using Match = std::function<bool(const std::string& line, std::uint32_t seq)>;
  double now() const;
  void emit(RigEvent::Kind kind, std::string text);
  // All below run with io_ held.
  void open_and_sync(double ready_wait_s);  // throws gs::Error
  Result transact_once(const std::string& command, std::uint32_t seq, const Match& match, std::string* reply);
  Result transact_retrying(const Make& make, const Match& match, std::string* reply);
  bool restore_mask();
  bool answers_ping();
  void mark_lost(const std::string& why);
  bool reconnect(double timeout_s);
  void command(char what, const Make& make, const Match& match, std::string* reply, bool keepalive);
  void keepalive_loop();
  void stop_keepalive();

  std::string path_;
  LightRigOptions opt_;
  std::chrono::steady_clock::time_point t0_;
  mutable std::mutex io_;
  std::unique_ptr<SerialPort> port_;
  std::string ready_line_;
  std::uint32_t seq_ = 0;
  bool need_restore_ = false;
  bool refuses_l_ = false;  // the board answered PONG but not L: no reconnect, no keep-alive
  std::string last_stray_;  // the last line that was no expected reply (for error messages)
  std::chrono::steady_clock::time_point last_ack_;
  RigStats stats_;
  std::atomic<std::uint8_t> mask_{0};
  std::atomic<bool> connected_{false};
  std::atomic<bool> closed_{false};
  std::atomic<bool> lockstep_{false};

  std::mutex wake_mu_;
  std::condition_variable wake_;
  std::atomic<bool> stop_{false};
  std::thread keepalive_;
};

}  // namespace gs::hardware
