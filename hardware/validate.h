// SPDX-License-Identifier: MIT
// The closed loop on the rig: tracker frames -> swarm statistics -> the scenario's controller ->
// lights, recorded. This is `globalswarm validate`.
//
// Why it exists: the paper's §V trials close the loop through a camera and eight relays instead
// of a simulator's state. Each complete tracker frame gives the swarm statistics (gs::swarm_stats
// of the tracked positions, velocities from the same ids in the previous frame) and the object's
// pose (its object line); gs::control() gives the global input u; kilobot::choose_lights() turns
// u's direction into a mask (nearest light, or two neighbours shared in time, per [kilobot]); the
// mask goes out through LightRig, acknowledged. Everything is recorded in the recording format
// (core/recording.h: robots.csv, lights.csv, object.csv, rig.toml) plus
//   rig_log.csv   t_s,kind,text   every line sent to and received from the firmware, and the
//                 driver's timeouts/reconnects (t_s: host clock since the run started)
//   loop.csv      frame_t_s,received_s,sent_s,acked_s,mask,mode,n_robots: one row per frame, the
//                 loop's latency (received -> acked, host clock)
// Recording times (robots, lights, object) are tracker times. The run stops, always with the
// lights switched off (L 0, acknowledged) and the files written, at the end of the tracker's
// stream, after duration_s of tracker time, on SIGINT/SIGTERM, and when no frame came for
// tracker_timeout_s.
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"

namespace gs::hardware {

class SignalGuard;

struct ValidateOptions {
  std::string port;                // serial device of the light firmware
  std::string tracker;             // file, FIFO, tcp://127.0.0.1:PORT or camera:SOURCE
  std::string rig;                 // camera:SOURCE: the rig.toml with the [camera] table
  std::string out;                 // recording folder (created)
  double duration_s = -1;          // tracker seconds from the first frame; < 0 = scenario's run.duration_s
  double tracker_timeout_s = 2.0;  // silence that stops the run
  double frame_flush_s = 0.03;     // silence that completes a tracker frame (TrackerOptions)
  double ready_wait_s = 3.0;       // LightRig: wait for READY after opening
  double camera_hz = 10.0;         // written to rig.toml
  bool verbose = false;            // every rig event on stderr
  /// An open-loop light program in place of the scenario's controller (hardware/light_program.h
  /// text form, e.g. "E:10 N:5 W:5 S:5"); "" = the scenario's kilobot.program_masks if it has
  /// any, else its controller. The run ends with the program (program_repeat passes) or at
  /// duration_s, whichever comes first.
  std::string program;
  int program_repeat = 0;  // passes of `program`; 0 = until the run ends
};

enum class StopReason { kDuration, kEndOfStream, kSignal, kTrackerSilent, kRigError };
const char* to_string(StopReason r);

struct ValidateResult {
  StopReason reason = StopReason::kDuration;
  int signal_number = 0;
  long frames = 0;
  long malformed = 0;  // tracker lines skipped as malformed
  long late = 0;
  long commands = 0;  // L commands acknowledged (loop + final off)
  long light_changes = 0;
  double first_theta_rad = 0, last_theta_rad = 0;  // the object's angle at the first / last frame
  bool has_object = false;
  double latency_mean_s = 0, latency_max_s = 0;  // frame complete -> L acknowledged
  double wall_s = 0;
  std::string error;          // kRigError: the driver's message
  std::string input_summary;  // camera:SOURCE: how the camera input went
  bool open_loop = false;     // a light program drove the lights, not the controller
  double tracker_span_s = 0;  // tracker time from the first frame to the last
  long gaps = 0;              // camera frames missing (by camera_hz)
  /// Warnings for the summary: e.g. the lights never changed although the controller ran.
  std::vector<std::string> warnings;
};

/// Runs the loop; `guard` must have been constructed before any other thread. Throws gs::Error
/// for bad options and when the port or tracker cannot be opened (nothing is written then).
ValidateResult run_validate(const Scenario& scenario, const ValidateOptions& options, const SignalGuard& guard);

/// Adds the summary's warnings to a finished run's result: the lights never changed (at most the
/// first mask) in 10 s or more of tracker time while the scenario's controller drove them, and the
/// scenario simulated for as long (same seed, the simulator's own loop) switches them. Without a
/// change the loop most likely hardly saw the swarm: frames lost to a rig faster than the host, a
/// frozen tracker. (hardware/validate_summary.cpp)
void add_summary_warnings(const Scenario& scenario, ValidateResult& result);

/// Light changes of the scenario's own closed loop simulated for span_s (core's World, lights
/// mode, the scenario's seed). For the summary's warning.
long simulated_light_changes(const Scenario& scenario, double span_s);

}  // namespace gs::hardware
