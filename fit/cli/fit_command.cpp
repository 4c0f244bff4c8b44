// SPDX-License-Identifier: MIT
// `globalswarm fit RECORDING --out calibration.toml [--report DIR]`.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <glog/logging.h>

#include "core/atomic_file.h"
#include "core/cli/registry.h"
#include "core/error.h"
#include "fit/fit.h"

namespace gs::fit {
namespace {

struct FitArgs {
  std::string recording, out, report, scenario = "kilobot";
  bool quiet = false, no_object = false, free_stretches = false;
  FitOptions opt;
};

void setup_fit(CLI::App& app) {
  auto a = std::make_shared<FitArgs>();
  auto* cmd = app.add_subcommand(
      "fit", "Calibrate the kilobot model (speed, response time, object friction) to a recording with Ceres");
  cmd->add_option("recording", a->recording, "Recording folder (robots.csv, lights.csv, [object.csv], [rig.toml])")
      ->required();
  cmd->add_option("--out", a->out, "calibration.toml to write")->required();
  cmd->add_option("--report", a->report, "Also write plots, residual histograms and an HTML page into DIR");
  cmd->add_option("--scenario", a->scenario,
                  "Scenario giving robot and object masses and contacts for stage 2 (default: kilobot)");
  cmd->add_option("--window", a->opt.window_s,
                  "With --change-segments: free-motion window after each light change, s (default 4)");
  cmd->add_option("--free-window", a->opt.free_window_s,
                  "Longest free-motion segment of one robot (free stretches are cut into pieces), s (default 10)");
  cmd->add_option("--light-delay", a->opt.light_delay_s,
                  "Time from a lights.csv row to the robots feeling it, s (default 0; the virtual rig: 1/60)");
  cmd->add_option("--free-clearance", a->opt.free_clearance_m,
                  "Free stretches: least gap to the walls and between robots' rims, m (default 0.01)");
  cmd->add_option("--jobs,-j", a->opt.jobs,
                  "Threads for stage 1's segment selection and stage 2's window replays (default 0 = one per "
                  "core); the result does not depend on it")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--holdout", a->opt.holdout_s,
                  "Leave the recording's last S seconds out of the fit and check the calibration's prediction of "
                  "them (summary lines; plots with --report), s (default 0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--holdout-window", a->opt.holdout_window_s,
                  "Check the held-out part in windows of this length, each from its recorded state, s (default 0: "
                  "one window)")
      ->check(CLI::NonNegativeNumber);
  auto* change = cmd->add_flag(
      "--change-segments", a->opt.change_segments,
      "Stage 1 on light-change segments (positions from 1 s before to 4 s after each change that follows a light "
      "phase of at least 2.5 s), when a slow light program gives enough of them, else free stretches. Their sds are "
      "too small (truth within 2 sd in 3-4 of 10 recordings on the virtual rig): for comparison only");
  cmd->add_flag("--free-stretches", a->free_stretches,
                "Stage 1 on free stretches (the innovations' fit) for every recording: the default, accepted for "
                "existing command lines")
      ->excludes(change);
  cmd->add_flag("--no-object", a->no_object, "Skip stage 2 (object friction)");
  cmd->add_flag("--quiet", a->quiet, "Print nothing but errors");
  cmd->callback([a] {
    static bool glog_ready = false;
    if (!glog_ready) {
      google::InitGoogleLogging("globalswarm");
      glog_ready = true;
    }
    Recording rec = read_recording(a->recording);
    Scenario base = load_scenario(a->scenario);
    a->opt.fit_object = !a->no_object;
    if (!a->report.empty() && !rec.robots.empty())  // the report replays the whole part it fitted
      a->opt.replay_s = rec.robots.back().t_s - rec.robots.front().t_s - a->opt.holdout_s;
    FitResult r = fit_recording(rec, base, a->opt);
    r.calibration.recording = a->recording;
    write_file_atomic(a->out, to_toml(r.calibration));
    if (!a->report.empty()) write_report(a->report, r, a->recording);
    const auto& c = r.calibration;
    auto show = [](const char* name, const CalibratedValue& v) {
      if (v.value) fmt::print("{:<16} {:.6g} (sd {:.2g})\n", name, *v.value, v.sd.value_or(NAN));
      else fmt::print("{:<16} {}\n", name, v.status);
    };
    if (!a->quiet) {
      show("speed_mps", c.speed_mps);
      show("response_time_s", c.response_time_s);
      if (c.has_object) show("ground_friction", c.ground_friction);
      fmt::print("{} samples in {} segments, residual RMS {:.3g} mm -> {}\n", c.samples, c.segments,
                 1e3 * c.residual_rms_m, a->out);
    }
    for (std::size_t i = 0; i < r.holdout.size(); ++i)
      if (!a->quiet) fmt::print("held out from {:.1f} s: {}\n", r.holdout_t0_s[i], check_summary(r.holdout[i]));
    for (const auto& m : r.holdout_notes) fmt::print(stderr, "globalswarm fit: warning: {}\n", m);
    for (const auto& m : r.messages) fmt::print(stderr, "globalswarm fit: warning: {}\n", m);
    // Exit 3: written, but a parameter could not be identified (never silently kept).
    if (!r.messages.empty()) gs::cli::set_exit_code(3);
  });
}

}  // namespace
}  // namespace gs::fit

GS_REGISTER_COMMAND(fit, 40, gs::fit::setup_fit);
