// SPDX-License-Identifier: MIT
// `globalswarm validate --port DEV --tracker SOURCE SCENARIO --out RECORDING [--duration S]`:
// the closed loop on the rig (hardware/validate.h), or on `globalswarm virtual-rig`.
// With --program "E:10 N:5 ..." [--repeat K] an open-loop light program replaces the controller.
//
// Exit codes: 0 at the end of the duration or of the tracker's stream; 3 when the tracker went
// silent for --tracker-timeout; 128 + N on signal N (Ctrl-C: 130); 2 for usage errors, a port or
// tracker that cannot be opened, and a rig lost in mid-run. In every case after the start the
// lights are off and the recording is written before it exits.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/cli/registry.h"
#include "core/error.h"
#include "core/scenario.h"
#include "hardware/signal_guard.h"
#include "hardware/validate.h"

namespace {

struct Args {
  std::string scenario;
  std::vector<std::string> sets;
  gs::hardware::ValidateOptions opt;
};

void run(const Args& a) {
  gs::hardware::SignalGuard guard;  // before the rig's keep-alive thread
  const gs::Scenario sc = gs::load_scenario(a.scenario, a.sets);
  const auto r = gs::hardware::run_validate(sc, a.opt, guard);
  fmt::print("stopped {} after {:.3f} s: frames={} malformed={} late={} light_changes={} commands={}\n",
             gs::hardware::to_string(r.reason), r.wall_s, r.frames, r.malformed, r.late, r.light_changes, r.commands);
  if (r.has_object)
    fmt::print("object theta_rad first={:.5f} last={:.5f} change_deg={:.2f}\n", r.first_theta_rad, r.last_theta_rad,
               (r.last_theta_rad - r.first_theta_rad) * 180.0 / 3.14159265358979323846);
  fmt::print("latency frame->ack mean_ms={:.3f} max_ms={:.3f}\n", 1e3 * r.latency_mean_s, 1e3 * r.latency_max_s);
  if (!r.input_summary.empty()) fmt::print("{}\n", r.input_summary);
  fmt::print("lights off; recording {}\n", a.opt.out);
  for (const auto& w : r.warnings) fmt::print("warning: {}\n", w);
  std::fflush(stdout);
  using R = gs::hardware::StopReason;
  switch (r.reason) {
    case R::kDuration:
    case R::kEndOfStream:
      break;
    case R::kSignal:
      gs::cli::set_exit_code(128 + r.signal_number);
      break;
    case R::kTrackerSilent:
      fmt::print(stderr, "globalswarm: validate: the tracker was silent for {} s\n", a.opt.tracker_timeout_s);
      gs::cli::set_exit_code(3);
      break;
    case R::kRigError:
      throw gs::Error("validate: " + r.error + " (recording written to " + a.opt.out + ")");
  }
}

void setup(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto& o = args->opt;
  auto* cmd = app.add_subcommand("validate", "Closed loop on the rig: tracker -> controller -> lights, recorded");
  cmd->add_option("scenario", args->scenario, "A built-in scenario name or a TOML path, e.g. rig-door")->required();
  cmd->add_option("--port", o.port, "Serial port of the light firmware (or the virtual rig's pty)")->required();
  cmd->add_option("--tracker", o.tracker,
                  "Tracker lines (a file, a FIFO or tcp://127.0.0.1:PORT), or camera:SOURCE (a video, /dev/videoN, "
                  "a URL) tracked here with --rig's camera")
      ->required();
  cmd->add_option("--rig", o.rig, "With --tracker camera:SOURCE: the rig.toml holding the [camera] table");
  cmd->add_option("--out", o.out, "Recording folder to write (created)")->required();
  cmd->add_option("--duration", o.duration_s, "Tracker seconds to run (default: the scenario's run.duration_s)");
  cmd->add_option("--tracker-timeout", o.tracker_timeout_s,
                  "Stop when no tracker frame came for this long, s (default 2)");
  cmd->add_option("--frame-flush", o.frame_flush_s, "Silence that completes a tracker frame, s (default 0.03)");
  cmd->add_option("--ready-wait", o.ready_wait_s, "Seconds to wait for the firmware's READY (default 3)");
  cmd->add_option("--camera-hz", o.camera_hz, "Nominal camera rate for rig.toml and gap counting (default 10)");
  cmd->add_option("--set", args->sets,
                  "Override a scenario field: KEY=VALUE, e.g. controller.torque.C=0.5 (repeatable)");
  cmd->add_option("--program", o.program,
                  "Open-loop light program in place of the controller: steps LIGHTS:SECONDS, e.g. \"E:10 N+NE:5 "
                  "0x05:5\"");
  cmd->add_option("--repeat", o.program_repeat, "Passes of --program (default 0: until --duration ends the run)");
  cmd->add_flag("--verbose", o.verbose, "Print every line sent and received, timestamped, on stderr");
  cmd->callback([args] { run(*args); });
}

}  // namespace
GS_REGISTER_COMMAND(validate, 61, setup);
