// SPDX-License-Identifier: MIT
// The predictive check (`globalswarm fit-check`): a calibration's replay of a recording that the fit
// did not use, compared with what was recorded. The swarm's mean and spread are what a global
// controller acts on, so their prediction errors say how far ahead the calibrated simulator can
// stand in for the rig.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "fit/fit.h"
#include "fit/tracks.h"

namespace gs::fit {

PredictionCheck check_prediction(const Recording& rec, const Scenario& base, const Calibration& cal) {
  if (rec.robots.empty()) throw Error("fit-check: the recording has no robots");
  if (rec.lights.empty()) throw Error("fit-check: the recording has no lights");
  detail::check_light_log(rec);
  if (!cal.speed_mps.value || !cal.response_time_s.value)
    throw Error("fit-check: the calibration has no speed_mps or response_time_s value");
  PredictionCheck c;
  const double t0 = rec.robots.front().t_s, span = rec.robots.back().t_s - t0;
  c.replay = replay_recording(rec, base, cal, t0, span);
  const Replay& r = c.replay;
  if (r.ids.empty()) throw Error("fit-check: no robot is detected in the recording's first frame");
  for (std::size_t k = 0; k < r.t_s.size(); ++k) {
    double rx = 0, ry = 0, sx = 0, sy = 0;
    long n = 0;
    for (std::size_t i = 0; i < r.ids.size(); ++i)
      if (std::isfinite(r.rec_x_m[i][k]) && std::isfinite(r.sim_x_m[i][k])) {
        rx += r.rec_x_m[i][k];
        ry += r.rec_y_m[i][k];
        sx += r.sim_x_m[i][k];
        sy += r.sim_y_m[i][k];
        ++n;
      }
    if (n == 0) continue;
    rx /= double(n);
    ry /= double(n);
    sx /= double(n);
    sy /= double(n);
    double rv = 0, sv = 0;
    for (std::size_t i = 0; i < r.ids.size(); ++i)
      if (std::isfinite(r.rec_x_m[i][k]) && std::isfinite(r.sim_x_m[i][k])) {
        rv += std::pow(r.rec_x_m[i][k] - rx, 2) + std::pow(r.rec_y_m[i][k] - ry, 2);
        sv += std::pow(r.sim_x_m[i][k] - sx, 2) + std::pow(r.sim_y_m[i][k] - sy, 2);
      }
    c.t_s.push_back(r.t_s[k] - r.t_s.front());
    c.mean_error_m.push_back(std::hypot(sx - rx, sy - ry));
    c.spread_error_m.push_back(std::sqrt(sv / double(n)) - std::sqrt(rv / double(n)));
    if (r.has_object) {
      c.object_error_m.push_back(std::hypot(r.sim_obj_x_m[k] - r.rec_obj_x_m[k], r.sim_obj_y_m[k] - r.rec_obj_y_m[k]));
      c.object_angle_error_rad.push_back(std::remainder(r.sim_obj_theta_rad[k] - r.rec_obj_theta_rad[k], M_PI));
    }
  }
  for (double h : {10.0, 30.0, 60.0, 120.0, 300.0}) {
    if (c.t_s.empty() || h > c.t_s.back() + 1e-9) break;
    double m = 0;
    for (std::size_t k = 0; k < c.t_s.size() && c.t_s[k] <= h + 1e-9; ++k) m = std::max(m, c.mean_error_m[k]);
    c.horizons_s.push_back(h);
    c.max_mean_error_m.push_back(m);
  }
  return c;
}

std::string check_summary(const PredictionCheck& c) {
  std::string line =
      fmt::format("{} robots, {:.1f} s; swarm mean error max", c.replay.ids.size(), c.t_s.empty() ? 0.0 : c.t_s.back());
  for (std::size_t i = 0; i < c.horizons_s.size(); ++i)
    line += fmt::format(" {:.4f} m within {:g} s{}", c.max_mean_error_m[i], c.horizons_s[i],
                        i + 1 < c.horizons_s.size() ? "," : "");
  if (!c.mean_error_m.empty())
    line +=
        fmt::format("; at the end: mean {:.4f} m, spread {:+.4f} m", c.mean_error_m.back(), c.spread_error_m.back());
  if (!c.object_error_m.empty())
    line += fmt::format(", object {:.4f} m {:+.2f} deg", c.object_error_m.back(),
                        c.object_angle_error_rad.back() * 180 / M_PI);
  if (!c.replay.error.empty()) line += "; the replay stopped: " + c.replay.error;
  return line;
}

}  // namespace gs::fit
