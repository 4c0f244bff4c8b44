// SPDX-License-Identifier: MIT
// LockstepGate: the virtual rig's lock-step mode (`virtual-rig --lockstep`).
//
// Why it exists: paced by the wall clock, the virtual rig and its host run on separate clocks, so
// a closed loop's light changes land wherever the host's latency puts them, and the recording
// depends on the machine's load and on --speed. In lock-step the rig advances one camera frame
// only once the host has answered the frame it published last: with any valid firmware command
// received after it (its light command). A host that answers every frame gets the same
// recording for the same seed, as fast as the CPUs allow. The gate counts the fake firmware's
// valid commands (FakeFirmware applies a command's mask before it counts it), so it works with
// whatever frame source the rig publishes to: tracker lines, or the camera's video.
//
// The first frame is published as soon as the reader is there, before the host may have opened
// the serial port; its answer is the host's first command. That needs a host that sends nothing
// but answers: the rig's firmware says `lockstep` in its READY line, and LightRig then sends no
// keep-alive (which would answer a frame the host is still tracking, with the previous mask) and
// waits long for acknowledgements (a retry would answer the next frame too). A host that answers
// each frame, however late (up to the timeout), then gets the same recording.
#pragma once

#include <string>

namespace gs::hardware {

class FakeFirmware;
class SignalGuard;

class LockstepGate {
 public:
  /// `timeout_s`: how long to wait for each frame's answer (the first one included) before giving up.
  LockstepGate(const FakeFirmware& firmware, double timeout_s);

  /// kHostLeft: the host closed the serial port after it had opened it (its run ended first).
  enum class Wait { kAnswered, kStopped, kTimeout, kHostLeft };

  /// Marks a frame as published: the next wait_for_answer() needs a command received after it.
  void published();
  /// Waits for a valid command received since the last published().
  Wait wait_for_answer(const SignalGuard& guard);
  /// The error line for a timeout, naming the frame's time (s, simulated).
  std::string timeout_message(double frame_t_s) const;

 private:
  Wait wait_beyond(long count, const SignalGuard& guard);

  const FakeFirmware& firmware_;
  double timeout_s_;
  long published_at_ = 0;   // valid commands counted when the last frame was published
  bool host_seen_ = false;  // the host has opened the serial port
};

}  // namespace gs::hardware
