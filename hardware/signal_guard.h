// SPDX-License-Identifier: MIT
// SignalGuard: turns SIGINT and SIGTERM into a stop request that a run loop can poll.
//
// Why it exists: Ctrl-C or a `kill` during a rig run must switch the lights off, which means
// the process must unwind normally (LightRig's destructor sends L 0) instead of dying in the
// default handler. A signal handler cannot safely talk to the serial port, so SignalGuard
// blocks the two signals in the calling thread (and so in every thread created after it) and
// waits for them with sigtimedwait() in its own thread. Construct it BEFORE any other thread
// (e.g. before the LightRig, whose keep-alive thread must inherit the mask). No global state:
// the flag lives in the object. A second signal while stopping is honoured at once with the
// default action, so a wedged stop can still be killed.
#pragma once

#include <signal.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace gs::hardware {

class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();  // restores the previous signal mask
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  bool stop_requested() const { return signal_.load() != 0; }
  int signal_number() const { return signal_.load(); }
  /// Sleeps up to `d`, returning early (true) when a stop was requested.
  bool wait_for(std::chrono::duration<double> d) const;

 private:
  sigset_t set_{}, old_{};
  std::atomic<int> signal_{0};
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace gs::hardware
