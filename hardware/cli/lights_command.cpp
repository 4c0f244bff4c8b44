// SPDX-License-Identifier: MIT
// `globalswarm lights`: switch the rig's lights by hand, or ask the firmware what is on.
//
//   globalswarm lights --port /dev/ttyACM0 --set N,NE      # on until Ctrl-C (or --hold S), then off
//   globalswarm lights --port /dev/ttyACM0 --mask 0x05 --hold 10
//   globalswarm lights --port /dev/ttyACM0 --off
//   globalswarm lights --port /dev/ttyACM0 --query          # prints "state 0x05 N,E"
//
// Lights that are set are held by the driver's keep-alive (the firmware switches everything off
// after 1 s of silence) and are switched off when the command ends, however it ends. Opening an
// Uno resets it, so --query on a board with auto-reset always reports 0x00.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "core/cli/registry.h"
#include "core/error.h"
#include "hardware/light_mask.h"
#include "hardware/light_rig.h"
#include "hardware/signal_guard.h"

namespace {

struct Args {
  std::string port;
  std::string set;
  std::string mask;
  bool off = false;
  bool query = false;
  double hold_s = -1;  // < 0: until interrupted
  double ready_wait_s = 3.0;
  bool verbose = false;
};

void run(const Args& a) {
  const int actions = int(!a.set.empty()) + int(!a.mask.empty()) + int(a.off) + int(a.query);
  if (actions != 1) throw gs::Error("lights: give exactly one of --set, --mask, --off, --query");
  if (!(a.ready_wait_s >= 0 && a.ready_wait_s <= 10)) throw gs::Error("lights: --ready-wait must be 0..10 s");
  if (!std::isfinite(a.hold_s)) throw gs::Error("lights: --hold must be a finite number of seconds");
  std::optional<std::uint8_t> mask;
  if (!a.set.empty()) mask = gs::hardware::parse_light_names(a.set);
  if (!a.mask.empty()) mask = gs::hardware::parse_mask_value(a.mask);
  if (a.off) mask = 0;

  gs::hardware::SignalGuard guard;  // before the rig's keep-alive thread exists
  gs::hardware::LightRigOptions opt;
  opt.ready_wait_s = a.ready_wait_s;
  opt.reconnect_timeout_s = 3.0;
  if (a.query) {
    opt.keepalive_period_s = 0;
    opt.lights_off_on_close = false;  // a query changes nothing
  }
  if (a.verbose)
    opt.on_event = [](const gs::hardware::RigEvent& e) {
      std::fprintf(stderr, "%10.4f %-12s %s\n", e.t_s, gs::hardware::to_string(e.kind), e.text.c_str());
    };
  gs::hardware::LightRig rig(a.port, opt);

  if (a.query) {
    const std::uint8_t m = rig.query();
    fmt::print("state 0x{:02x} {}\n", m, gs::hardware::light_names(m));
    return;
  }
  if (guard.stop_requested()) return;  // interrupted while connecting: the rig switches off
  rig.set_mask(*mask);
  if (*mask == 0) {
    fmt::print("lights off\n");
    return;
  }
  fmt::print("lights on: 0x{:02x} {}{}\n", *mask, gs::hardware::light_names(*mask),
             a.hold_s < 0 ? " (Ctrl-C switches them off)" : "");
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  auto lost_since = std::optional<std::chrono::steady_clock::time_point>();
  for (;;) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (a.hold_s >= 0 && elapsed >= a.hold_s) break;
    if (guard.wait_for(std::chrono::duration<double>(0.05))) {
      fmt::print(stderr, "lights: signal {}, switching off\n", guard.signal_number());
      break;
    }
    if (!rig.connected()) {
      if (!lost_since) lost_since = std::chrono::steady_clock::now();
      if (std::chrono::steady_clock::now() - *lost_since > std::chrono::seconds(5))
        throw gs::Error("lights: lost the rig on '" + a.port + "' and it did not come back within 5 s");
    } else {
      lost_since.reset();
    }
  }
  rig.close();  // L 0, acknowledged
  fmt::print("lights off\n");
}

void setup(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("lights", "Switch the rig's lights (8-relay Arduino) or query them");
  cmd->add_option("--port", args->port, "Serial port of the light firmware, e.g. /dev/ttyACM0")->required();
  cmd->add_option("--set", args->set, "Lights to switch on, e.g. N,NE (N NE E SE S SW W NW)");
  cmd->add_option("--mask", args->mask, "Lights as a mask 0..255 or 0x00..0xff (bit 0 = N ... bit 7 = NW)");
  cmd->add_flag("--off", args->off, "Switch every light off");
  cmd->add_flag("--query", args->query, "Print the firmware's light state");
  cmd->add_option("--hold", args->hold_s, "With --set/--mask: seconds to keep them on (default: until Ctrl-C)");
  cmd->add_option("--ready-wait", args->ready_wait_s, "Seconds to wait for READY after opening (default 3)");
  cmd->add_flag("--verbose", args->verbose, "Print every line sent and received, timestamped, on stderr");
  cmd->callback([args] { run(*args); });
}

}  // namespace
GS_REGISTER_COMMAND(lights, 60, setup);
