// SPDX-License-Identifier: MIT
#include "hardware/lockstep.h"

#include <fmt/core.h>

#include <chrono>

#include "core/error.h"
#include "hardware/fake_firmware.h"
#include "hardware/signal_guard.h"

namespace gs::hardware {

LockstepGate::LockstepGate(const FakeFirmware& firmware, double timeout_s)
    : firmware_(firmware), timeout_s_(timeout_s) {
  if (!(timeout_s > 0 && timeout_s <= 3600)) throw Error("virtual-rig: --lockstep-timeout must be in (0, 3600] s");
}

LockstepGate::Wait LockstepGate::wait_beyond(long count, const SignalGuard& guard) {
  using Clock = std::chrono::steady_clock;
  const auto until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s_));
  // Spin briefly first (an answer to tracker lines usually comes within a millisecond), then
  // sleep in short slices.
  for (int spin = 0; spin < 2000; ++spin)
    if (firmware_.valid_commands() > count) return Wait::kAnswered;
  while (firmware_.valid_commands() <= count) {
    if (guard.stop_requested()) return Wait::kStopped;
    const bool open = firmware_.host_open();
    if (open) host_seen_ = true;
    else if (host_seen_) return Wait::kHostLeft;
    if (Clock::now() >= until) return Wait::kTimeout;
    if (guard.wait_for(std::chrono::microseconds(200))) return Wait::kStopped;
  }
  return Wait::kAnswered;
}

void LockstepGate::published() { published_at_ = firmware_.valid_commands(); }

LockstepGate::Wait LockstepGate::wait_for_answer(const SignalGuard& guard) { return wait_beyond(published_at_, guard); }

std::string LockstepGate::timeout_message(double frame_t_s) const {
  if (firmware_.valid_commands() == 0)
    return fmt::format(
        "virtual-rig: lock-step: no command from the host on the serial port within {} s (--lockstep-timeout): "
        "is validate running against this rig?",
        timeout_s_);
  return fmt::format(
      "virtual-rig: lock-step: the host did not answer the frame at t_s={:.3f} within {} s (--lockstep-timeout)",
      frame_t_s, timeout_s_);
}

}  // namespace gs::hardware
