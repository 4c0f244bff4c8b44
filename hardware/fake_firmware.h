// SPDX-License-Identifier: MIT
// FakeFirmware: the light firmware's protocol, served on a pseudo-terminal by a host thread.
//
// Why it exists: the serial driver's tests (acknowledgements, retries, keep-alive, reconnection,
// timeouts, lights off on exit) and the virtual rig need a board that is not there. This runs
// the firmware's own parser and reply code (firmware/protocol.c) on the master side of an
// openpty() pair, with the firmware's 1 s silence timeout, and behaves like an Uno on USB:
//  * the slave is reached through a symlink (`link_path`), as /dev/serial/by-id/... is, so that
//    vanish() + reappear() (a new /dev/pts/N behind the same name) is an unplug and re-plug;
//  * with reset_on_open (the default), every open of the slave "resets" it: the mask goes to 0,
//    pending bytes are discarded and READY is sent after boot_delay_s; without it, it is a board
//    whose auto-reset is disabled (the host has to ping);
//  * faults can be injected: drop the next N replies, delay every reply, go mute, or ignore `L`.
// Every mask change is kept (with time) and reported through on_mask, for the virtual rig.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gs::hardware {

struct FakeFirmwareOptions {
  std::string link_path;       // symlink to the slave; "" = use the /dev/pts/N name itself
  bool reset_on_open = true;   // an Uno's auto-reset on open
  double boot_delay_s = 0.02;  // open -> READY (a real Uno's bootloader takes ~1.5 s)
  double timeout_s = 1.0;      // silence -> lights off + TIMEOUT (GSL_TIMEOUT_MS)
  double reply_delay_s = 0;    // added before every reply
  /// Appended to the READY line after a space ("" = none): the virtual rig's "lockstep" tells the
  /// host's driver that this board's time stands still until the host answers (light_rig.h).
  std::string ready_note;
  std::function<double()> clock_s;  // for mask_history and on_mask; default steady since start
  std::function<void(double t_s, std::uint8_t mask)> on_mask;  // called from the fake's thread
};

class FakeFirmware {
 public:
  explicit FakeFirmware(FakeFirmwareOptions options = {});  // throws gs::Error
  ~FakeFirmware();
  FakeFirmware(const FakeFirmware&) = delete;
  FakeFirmware& operator=(const FakeFirmware&) = delete;

  /// The name for the host to open (the symlink, or /dev/pts/N).
  std::string path() const;
  std::uint8_t mask() const { return mask_.load(); }

  /// Unplug: closes the master and removes the symlink; the host sees hang-up / EIO.
  void vanish();
  /// Re-plug: a new pseudo-terminal behind the same symlink, freshly booted (mask 0).
  void reappear();
  /// A firmware reset (watchdog, brown-out) without unplugging: lights off, READY after the boot delay.
  void reset() { reset_requested_ = true; }
  /// The next `n` replies are swallowed (the commands still take effect, as with a lost ack).
  void drop_replies(int n) { drop_replies_ = n; }
  /// While mute, nothing is read or answered (a hung board); the timeout still runs.
  void set_mute(bool mute) { mute_ = mute; }
  void set_reply_delay(double s) { reply_delay_us_ = long(s * 1e6); }
  /// While set, `L` lines are read but neither applied nor answered, and do not count as valid
  /// (P and Q still are): a board running some other sketch that happens to answer pings.
  void set_ignore_lights(bool ignore) { ignore_lights_ = ignore; }

  struct Change {
    double t_s;
    std::uint8_t mask;
  };
  std::vector<Change> mask_history() const;
  std::vector<std::string> received_lines() const;
  long timeouts() const { return timeouts_.load(); }
  long valid_commands() const { return valid_.load(); }
  long invalid_commands() const { return invalid_.load(); }
  long opens() const { return opens_.load(); }
  /// Whether a host holds the port open now (after its first open; false after it closed it).
  bool host_open() const { return host_open_.load(); }

 private:
  void open_pty();   // with mu_ held
  void close_pty();  // with mu_ held
  void run();
  void set_mask_locked(std::uint8_t m);
  void write_locked(const char* s, std::size_t n);
  double now() const;

  FakeFirmwareOptions opt_;
  std::chrono::steady_clock::time_point t0_;
  mutable std::mutex mu_;
  int master_ = -1;
  long generation_ = 0;  // bumped by every open/close of the pty, so the thread notices
  std::string slave_name_;
  std::atomic<std::uint8_t> mask_{0};
  std::atomic<int> drop_replies_{0};
  std::atomic<bool> mute_{false};
  std::atomic<bool> ignore_lights_{false};
  std::atomic<bool> reset_requested_{false};
  std::atomic<bool> host_open_{false};
  std::atomic<long> reply_delay_us_{0};
  std::atomic<long> timeouts_{0}, valid_{0}, invalid_{0}, opens_{0};
  std::vector<Change> history_;
  std::vector<std::string> received_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace gs::hardware
