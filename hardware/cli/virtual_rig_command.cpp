// SPDX-License-Identifier: MIT
// `globalswarm virtual-rig SCENARIO [--duration S] [--speed K]`: the rig with no hardware.
//
// Simulated kilobots (hardware/virtual_table.h) under the lights, a pseudo-terminal that speaks
// the firmware's protocol (FakeFirmware: the firmware's own parser, its 1 s timeout), and the
// overhead camera's lines on 127.0.0.1 (TrackerServer) or, with --tracker-fifo PATH, into a
// FIFO (TrackerFifo). The mask a host switches on over the pty drives the simulated lights. Its
// first two stdout lines, flushed, are
//     serial /dev/pts/N
//     tracker tcp://127.0.0.1:PORT        (or: tracker PATH)
// so that `globalswarm validate --port ... --tracker ...` can run end to end; with --camera-url a
// third, `camera tcp://127.0.0.1:PORT rig RIG.toml`, for `validate --tracker camera:URL --rig
// RIG.toml` (hardware/camera_stream.h). The simulation
// starts when the first tracker reader connects (or after --wait s) and steps at the wall-clock
// rate times --speed (0 = as fast as it can). At the end it closes the tracker stream, waits
// (at most --linger s) for the host to switch the lights off and go quiet, and prints `done t_s=.. door_theta_rad=..`.
// With --lockstep it advances one camera frame only once the host answered the last one
// (hardware/lockstep.h): deterministic, unpaced; exit 3 when no answer came for --lockstep-timeout.
// Its camera then streams Motion JPEG (hardware/camera_stream.h).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "core/cli/registry.h"
#include "core/error.h"
#include "core/scenario.h"
#include "hardware/camera_stream.h"
#include "hardware/fake_firmware.h"
#include "hardware/lockstep.h"
#include "hardware/signal_guard.h"
#include "hardware/tracker_fifo.h"
#include "hardware/tracker_server.h"
#include "hardware/virtual_table.h"

namespace {

struct Args {
  std::string scenario;
  std::vector<std::string> sets;
  double duration_s = -1;  // < 0: the scenario's run.duration_s
  double speed = 1.0;
  double camera_hz = 10.0;
  double wait_s = 30.0;
  double linger_s = 3.0;
  int tcp_port = 0;
  std::string fifo;
  std::string link;
  long seed = -1;
  std::string camera_url, camera_rig, camera_size = "1280x720";  // the filmed table (hardware/camera_stream.h)
  bool lockstep = false;
  double lockstep_timeout_s = 10.0;
};

using Clock = std::chrono::steady_clock;

void run(const Args& a) {
  if (!(a.speed >= 0 && std::isfinite(a.speed))) throw gs::Error("virtual-rig: --speed must be >= 0 (0 = unpaced)");
  if (!(a.camera_hz > 0 && a.camera_hz <= 1000)) throw gs::Error("virtual-rig: --camera-hz must be in (0, 1000]");
  if (!(a.wait_s >= 0 && a.wait_s <= 3600)) throw gs::Error("virtual-rig: --wait must be 0..3600 s");
  if (!(a.linger_s >= 0 && a.linger_s <= 60)) throw gs::Error("virtual-rig: --linger must be 0..60 s");
  if (a.tcp_port < 0 || a.tcp_port > 65535) throw gs::Error("virtual-rig: --tcp-port must be 0..65535");
  std::vector<std::string> sets = a.sets;
  if (a.seed >= 0) sets.push_back("run.seed=" + std::to_string(a.seed));
  gs::Scenario sc = gs::load_scenario(a.scenario, sets);
  const double duration_s = a.duration_s >= 0 ? a.duration_s : sc.run.duration_s;
  if (!std::isfinite(duration_s)) throw gs::Error("virtual-rig: --duration must be finite");

  gs::hardware::SignalGuard guard;  // before any other thread
  gs::hardware::VirtualTable table(sc);
  if (!a.fifo.empty() && a.tcp_port != 0) throw gs::Error("virtual-rig: give --tracker-fifo or --tcp-port, not both");
  std::unique_ptr<gs::hardware::TrackerPublisher> server_ptr;
  if (a.fifo.empty()) server_ptr = std::make_unique<gs::hardware::TrackerServer>(a.tcp_port);
  else server_ptr = std::make_unique<gs::hardware::TrackerFifo>(a.fifo);
  auto& server = *server_ptr;
  std::atomic<std::uint8_t> lit{0};
  gs::hardware::FakeFirmwareOptions fo;
  fo.link_path = a.link;
  fo.on_mask = [&lit](double, std::uint8_t m) { lit.store(m); };
  if (a.lockstep) {
    // The host's driver learns from READY that it must only answer (hardware/lockstep.h); the
    // board's time stands still while it waits, so its silence timeout is the gate's.
    fo.ready_note = "lockstep";
    fo.timeout_s = a.lockstep_timeout_s + 1;
  }
  gs::hardware::FakeFirmware firmware(fo);

  std::unique_ptr<gs::hardware::CameraStream> camera;
  if (!a.camera_url.empty()) {
    gs::hardware::CameraStreamOptions co;
    co.url = a.camera_url;
    co.rig_toml = a.camera_rig;
    co.camera_hz = a.camera_hz;
    co.lockstep = a.lockstep;  // Motion JPEG: each frame decodable as it arrives
    const auto x = a.camera_size.find('x');
    if (x == std::string::npos || !(co.width_px = std::atoi(a.camera_size.c_str())) ||
        !(co.height_px = std::atoi(a.camera_size.c_str() + x + 1)))
      throw gs::Error("virtual-rig: --camera-size must be WxH, e.g. 1280x720");
    camera = std::make_unique<gs::hardware::CameraStream>(sc, co);
    camera->submit(table);  // the first frame waits in ffmpeg for the reader
    camera->wait_listening(60);
  }
  fmt::print("serial {}\ntracker {}\n", firmware.path(), server.spec());
  if (camera) fmt::print("camera {} rig {}\n", camera->url(), camera->rig_toml());
  std::fflush(stdout);

  // Start when the reader is there: the tracker lines' or, with a camera, the video's.
  const auto wait_until = Clock::now() + std::chrono::duration<double>(a.wait_s);
  while ((camera ? !camera->connected() : server.readers() == 0) && Clock::now() < wait_until &&
         !guard.stop_requested()) {
    server.poll_accept();
    guard.wait_for(std::chrono::milliseconds(10));
  }

  const double dt = sc.physics.dt_s;
  const long steps = std::lround(duration_s / dt);
  const long frame_every = std::max(1L, std::lround(1.0 / (a.camera_hz * dt)));
  const auto t0 = Clock::now();
  long lit_steps = 0;
  gs::hardware::LockstepGate gate(firmware, a.lockstep_timeout_s);
  bool timed_out = false;
  // Frame 0 (the camera's was queued above): in lock-step its answer is the host's first
  // command, so the gate counts from 0.
  server.publish(table.frame());
  for (long k = 1; k <= steps && !guard.stop_requested() && !timed_out; ++k) {
    if (a.lockstep && (k - 1) % frame_every == 0) {  // a frame was published: its answer first
      const auto w = gate.wait_for_answer(guard);
      if (w == gs::hardware::LockstepGate::Wait::kStopped) break;
      if (w == gs::hardware::LockstepGate::Wait::kHostLeft) {  // its run ended first (--duration, --program)
        fmt::print(stderr, "virtual-rig: lock-step: the host closed the serial port at t_s={:.3f}\n", table.time_s());
        break;
      }
      if (w == gs::hardware::LockstepGate::Wait::kTimeout) {
        fmt::print(stderr, "globalswarm: {}\n", gate.timeout_message(table.time_s()));
        timed_out = true;
        break;
      }
    } else if (a.speed > 0 && !a.lockstep) {
      const auto due =
          t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(double(k) * dt / a.speed));
      const auto now = Clock::now();
      if (due > now && guard.wait_for(due - now)) break;
    }
    const std::uint8_t m = lit.load();
    if (m != 0) ++lit_steps;
    table.step(m);
    if (k % frame_every == 0) {
      gate.published();  // first: the host may answer before publish() returns
      server.publish(table.frame());
      if (camera) camera->submit(table);
    }
  }
  const long camera_frames = camera ? camera->finish() : 0;
  // End of the stream: close the tracker, so a host sees its end, then give the host a bounded
  // time to switch the lights off and let go of the port (the firmware keeps answering).
  const long dropped = server.frames_dropped();
  server_ptr.reset();
  const auto linger_until = Clock::now() + std::chrono::duration<double>(a.linger_s);
  long last_commands = firmware.valid_commands();
  auto quiet_since = Clock::now();
  while (Clock::now() < linger_until && !guard.stop_requested()) {
    guard.wait_for(std::chrono::milliseconds(20));
    const long c = firmware.valid_commands();
    if (c != last_commands) {
      last_commands = c;
      quiet_since = Clock::now();
    } else if (firmware.mask() == 0 && Clock::now() - quiet_since > std::chrono::milliseconds(300)) {
      break;
    }
  }
  const double theta = table.has_object() ? table.object_pose().theta_rad : std::nan("");
  fmt::print("done t_s={:.3f} door_theta_rad={:.5f} lit_fraction={:.3f} frames_dropped={} commands={} timeouts={}{}\n",
             table.time_s(), theta,
             steps > 0 ? double(lit_steps) / double(table.step_index() ? table.step_index() : 1) : 0.0, dropped,
             firmware.valid_commands(), firmware.timeouts(),
             camera ? fmt::format(" camera_frames={}", camera_frames) : std::string());
  std::fflush(stdout);
  if (guard.stop_requested()) gs::cli::set_exit_code(128 + guard.signal_number());
  else if (timed_out) gs::cli::set_exit_code(3);
}

void setup(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("virtual-rig",
                                 "Simulated kilobots under the lights: a firmware pty and tracker lines, for validate");
  cmd->add_option("scenario", args->scenario, "A kilobot scenario (physics.input = \"lights\"), e.g. rig-door")
      ->required();
  cmd->add_option("--duration", args->duration_s, "Simulated seconds (default: the scenario's run.duration_s)");
  cmd->add_option("--speed", args->speed, "Simulated seconds per wall-clock second (default 1; 0 = unpaced)");
  cmd->add_option("--camera-hz", args->camera_hz, "Tracker frames per simulated second (default 10)");
  cmd->add_option("--wait", args->wait_s, "Seconds to wait for a tracker reader before starting (default 30)");
  cmd->add_option("--linger", args->linger_s,
                  "Seconds to keep the pty up after the end for the host to switch off (3)");
  cmd->add_option("--tcp-port", args->tcp_port, "Tracker port on 127.0.0.1 (default: a free one)");
  cmd->add_option("--tracker-fifo", args->fifo,
                  "Write the tracker lines into this FIFO instead of TCP (made if absent, removed at the end)");
  cmd->add_option("--link", args->link, "Also reach the pty through this symlink (like /dev/serial/by-id/...)");
  cmd->add_option("--seed", args->seed, "Random seed (overrides run.seed)");
  cmd->add_option("--camera-url", args->camera_url,
                  "Also stream the overhead camera's view as H.264 (MPEG-TS; with --lockstep multipart Motion JPEG, "
                  "decodable frame by frame) at tcp://127.0.0.1:PORT, for validate --tracker camera:URL; the run "
                  "starts when its reader connects");
  cmd->add_option("--camera-rig", args->camera_rig,
                  "The camera's rig.toml ([camera]): read if it exists, else the default camera is written there");
  cmd->add_option("--camera-size", args->camera_size, "The camera's image size WxH (default 1280x720)");
  cmd->add_option("--set", args->sets, "Override a scenario field: KEY=VALUE (repeatable)");
  cmd->add_flag("--lockstep", args->lockstep,
                "Advance one camera frame only once the host answered the last one (deterministic; ignores --speed; "
                "the firmware's READY ends in 'lockstep', and LightRig then sends no keep-alive)");
  cmd->add_option("--lockstep-timeout", args->lockstep_timeout_s,
                  "With --lockstep: seconds to wait for the host's answer before stopping with exit 3 (default 10)");
  cmd->callback([args] { run(*args); });
}

}  // namespace
GS_REGISTER_COMMAND(virtual_rig, 62, setup);
