// SPDX-License-Identifier: MIT
// `globalswarm fit-check CALIBRATION RECORDING [--scenario NAME] [--report DIR] [--light-delay S]`:
// the predictive check of a calibration on a recording the fit did not use (fit/fit.h,
// check_prediction). Prints one summary line: the swarm mean's largest prediction error within
// 10, 30, 60, ... s, the final mean and spread errors, and the object's when there is one.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/calibration.h"
#include "core/cli/registry.h"
#include "core/error.h"
#include "fit/fit.h"

namespace gs::fit {
namespace {

struct CheckArgs {
  std::string calibration, recording, report, scenario = "kilobot";
  double light_delay_s = 0;
};

void run_check(const CheckArgs& a) {
  const Calibration cal = read_calibration(a.calibration);
  Recording rec = read_recording(a.recording);
  if (!(std::abs(a.light_delay_s) < 1.0)) throw Error("fit-check: --light-delay must be within (-1, 1) s");
  for (auto& l : rec.lights) l.t_s += a.light_delay_s;
  const Scenario base = load_scenario(a.scenario);
  const PredictionCheck c = check_prediction(rec, base, cal);
  if (!a.report.empty()) write_check_report(a.report, c, a.recording);
  fmt::print("fit-check {}: {}\n", a.recording, check_summary(c));
}

void setup_fit_check(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand(
      "fit-check", "Predictive check: replay a recording the fit did not use with a calibration, errors over time");
  cmd->add_option("calibration", a->calibration, "calibration.toml from globalswarm fit")->required();
  cmd->add_option("recording", a->recording, "Recording folder (robots.csv, lights.csv, [object.csv], [rig.toml])")
      ->required();
  cmd->add_option("--scenario", a->scenario, "Scenario giving masses and contacts (default: kilobot)");
  cmd->add_option("--report", a->report, "Write check.csv and index.html (plots of the errors over time) into DIR");
  cmd->add_option("--light-delay", a->light_delay_s,
                  "Time from a lights.csv row to the robots feeling it, s (default 0; the virtual rig: 1/60)");
  cmd->callback([a] { run_check(*a); });
}

}  // namespace
}  // namespace gs::fit

GS_REGISTER_COMMAND(fit_check, 41, gs::fit::setup_fit_check);
