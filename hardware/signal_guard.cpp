// SPDX-License-Identifier: MIT
#include "hardware/signal_guard.h"

#include <pthread.h>

#include <ctime>

namespace gs::hardware {

SignalGuard::SignalGuard() {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set_, &old_);
  thread_ = std::thread([this] {
    const timespec tick{0, 20 * 1000 * 1000};
    while (!quit_.load()) {
      int sig = sigtimedwait(&set_, nullptr, &tick);
      if (sig <= 0) continue;
      if (signal_.load() != 0) {  // second signal: the default action, now
        signal(sig, SIG_DFL);
        pthread_sigmask(SIG_UNBLOCK, &set_, nullptr);
        raise(sig);
      }
      signal_ = sig;
    }
  });
}

SignalGuard::~SignalGuard() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
  pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

bool SignalGuard::wait_for(std::chrono::duration<double> d) const {
  const auto end =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(d);
  while (std::chrono::steady_clock::now() < end) {
    if (stop_requested()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return stop_requested();
}

}  // namespace gs::hardware
