// SPDX-License-Identifier: MIT
#include "fit/fit.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "core/world.h"
#include "fit/object_stage.h"
#include "fit/robot_stage.h"
#include "fit/tracks.h"

namespace gs::fit {
namespace {

using detail::mask_at;
using detail::object_at;
using detail::Track;
using detail::track_at;
using detail::use_recorded_rig;

// The simulator set up like the rig of the recording, in lights mode with the fitted robot
// parameters (the object's friction too when it was identified), no heading noise.
Scenario rig_scenario(const Recording& rec, const Scenario& base, const Calibration& cal) {
  Scenario s = base;
  use_recorded_rig(rec, s);
  if (cal.speed_mps.value) s.kilobot.speed_mps = *cal.speed_mps.value;
  if (cal.response_time_s.value) s.kilobot.response_time_s = *cal.response_time_s.value;
  if (cal.ground_friction.value) s.physics.object_ground_friction = *cal.ground_friction.value;
  s.kilobot.heading_noise_rad = 0;
  s.noise.brownian_force_N = 0;
  return s;
}

Replay replay_tracks(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks,
                     const Calibration& cal, double t_start_s, double replay_s) {
  Replay out;
  if (rec.robots.empty() || rec.lights.empty()) return out;
  Scenario s = rig_scenario(rec, base, cal);
  // The first recorded frame at or after t_start_s.
  double t0 = rec.robots.back().t_s;
  for (const auto& d : rec.robots)
    if (d.t_s >= t_start_s - 1e-9) {
      t0 = d.t_s;
      break;
    }
  const bool with_object = !rec.object.empty() && base.object.kind != ObjectKind::none;
  if (with_object) {
    Pose o;
    object_at(rec.object, t0, o);
    s.object.x_m = o.x_m;  // a door's centre follows from its pivot (the scenario's) and angle
    s.object.y_m = o.y_m;
    s.object.theta_rad = o.theta_rad;
    // The fitted friction when there is one; a door without it keeps the scenario's contact.
    if (s.object.kind == ObjectKind::rectangle || cal.ground_friction.value)
      s.physics.object_contact = ObjectContact::coulomb;
    out.has_object = true;
  } else {
    s.object.kind = ObjectKind::none;
  }
  std::vector<Vec2> starts;
  std::vector<const Track*> trs;
  for (const auto& [id, tr] : tracks) {
    Vec2 p;
    if (!track_at(tr, t0, 0.2, p)) continue;
    out.ids.push_back(id);
    starts.push_back(p);
    trs.push_back(&tr);
  }
  if (starts.empty()) return out;
  for (const auto& d : rec.robots)
    if (d.t_s <= t0 + replay_s + 1e-9 && (out.t_s.empty() || d.t_s > out.t_s.back())) out.t_s.push_back(d.t_s);
  const std::size_t nr = starts.size(), nf = out.t_s.size();
  auto nan_grid = [&] { return std::vector<std::vector<double>>(nr, std::vector<double>(nf, NAN)); };
  out.rec_x_m = nan_grid();
  out.rec_y_m = nan_grid();
  out.sim_x_m = nan_grid();
  out.sim_y_m = nan_grid();
  out.rms_m.assign(nf, NAN);
  if (out.has_object) {
    out.rec_obj_x_m.assign(nf, NAN);
    out.rec_obj_y_m.assign(nf, NAN);
    out.rec_obj_theta_rad.assign(nf, NAN);
    out.sim_obj_x_m.assign(nf, NAN);
    out.sim_obj_y_m.assign(nf, NAN);
    out.sim_obj_theta_rad.assign(nf, NAN);
  }
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t k = 0; k < nf; ++k) {
      const auto& tr = *trs[i];
      auto it = std::lower_bound(tr.t.begin(), tr.t.end(), out.t_s[k]);
      if (it != tr.t.end() && *it == out.t_s[k]) {
        const std::size_t j = std::size_t(it - tr.t.begin());
        out.rec_x_m[i][k] = tr.x[j];
        out.rec_y_m[i][k] = tr.y[j];
      }
    }
  s.kilobot.program_masks = {double(mask_at(rec.lights, t0))};
  s.kilobot.program_period_s = 1e9;
  try {
    World world(s, starts, {});
    const double dt = s.physics.dt_s;
    std::size_t li = 0;
    while (li < rec.lights.size() && rec.lights[li].t_s <= t0) ++li;
    for (std::size_t k = 0; k < nf;) {
      const double t = t0 + world.time_s();
      if (out.t_s[k] <= t + 0.5 * dt) {
        const auto pos = world.robot_positions();
        double ss = 0;
        long n = 0;
        for (std::size_t i = 0; i < nr; ++i) {
          out.sim_x_m[i][k] = pos[i].x;
          out.sim_y_m[i][k] = pos[i].y;
          if (std::isfinite(out.rec_x_m[i][k])) {
            ss += std::pow(pos[i].x - out.rec_x_m[i][k], 2) + std::pow(pos[i].y - out.rec_y_m[i][k], 2);
            ++n;
          }
        }
        if (n > 0) out.rms_m[k] = std::sqrt(ss / double(n));
        if (out.has_object) {
          Pose o;
          object_at(rec.object, out.t_s[k], o);
          const Pose so = world.measurement().object;
          out.rec_obj_x_m[k] = o.x_m;
          out.rec_obj_y_m[k] = o.y_m;
          out.rec_obj_theta_rad[k] = o.theta_rad;
          out.sim_obj_x_m[k] = so.x_m;
          out.sim_obj_y_m[k] = so.y_m;
          out.sim_obj_theta_rad[k] = so.theta_rad;
        }
        ++k;
        continue;
      }
      // Lights recorded at t act from the step that starts at t, as in the recorded run.
      while (li < rec.lights.size() && rec.lights[li].t_s <= t + dt + 1e-9)
        world.set_light_override(int(rec.lights[li++].mask));
      world.step();
    }
  } catch (const Error& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace

Replay replay_recording(const Recording& rec, const Scenario& base, const Calibration& cal, double t_start_s,
                        double replay_s) {
  return replay_tracks(rec, base, detail::clean_tracks(rec, FitOptions{}.outlier_m), cal, t_start_s, replay_s);
}

FitResult fit_recording(const Recording& recorded, const Scenario& base, const FitOptions& opt) {
  if (opt.light_delay_s != 0 && !(std::abs(opt.light_delay_s) < 1.0))
    throw Error("fit: --light-delay must be within (-1, 1) s");
  Recording delayed;
  if (opt.light_delay_s != 0) {  // the robots feel each recorded change light_delay_s later
    delayed = recorded;
    for (auto& l : delayed.lights) l.t_s += opt.light_delay_s;
  }
  const Recording& full = opt.light_delay_s != 0 ? delayed : recorded;
  detail::check_light_log(recorded);
  // The held-out part: left out of both stages, replayed by the predictive check below.
  Recording head;
  const double t_first = full.robots.empty() ? 0 : full.robots.front().t_s;
  const double t_last = full.robots.empty() ? 0 : full.robots.back().t_s;
  const double t_cut = t_last - opt.holdout_s;
  if (opt.holdout_s < 0 || (opt.holdout_s > 0 && !(t_cut - t_first >= 1.0)))
    throw Error(fmt::format("fit: --holdout {} s leaves less than 1 s of the {:.1f} s recording to fit", opt.holdout_s,
                            t_last - t_first));
  if (opt.holdout_s > 0) head = detail::cut_recording(full, t_first, t_cut);
  const Recording& rec = opt.holdout_s > 0 ? head : full;
  FitResult res;
  auto& cal = res.calibration;
  const auto tracks = detail::clean_tracks(rec, opt.outlier_m);
  if (!rec.robots.empty()) cal.time_span_s = rec.robots.back().t_s - rec.robots.front().t_s;
  detail::fit_robots(rec, base, tracks, opt, res);

  cal.has_object = !rec.object.empty();
  if (cal.has_object && opt.fit_object) detail::fit_object(rec, base, tracks, opt, res);
  else if (cal.has_object) cal.ground_friction.status = "not fitted";
  if (opt.replay_s > 0)
    res.replay = replay_tracks(rec, base, tracks, res.calibration, rec.robots.empty() ? 0 : rec.robots.front().t_s,
                               opt.replay_s);
  if (opt.holdout_s > 0 && cal.speed_mps.value && cal.response_time_s.value) {
    const double w = opt.holdout_window_s > 0 ? opt.holdout_window_s : opt.holdout_s;
    for (double ta = t_cut; ta < t_last - 1.0; ta += w) {
      try {
        res.holdout.push_back(check_prediction(detail::cut_recording(full, ta, std::min(t_last, ta + w)), base, cal));
        res.holdout_t0_s.push_back(ta);
      } catch (const Error& e) {
        res.holdout_notes.push_back(fmt::format("the held-out window from {:.1f} s was not checked: {}", ta, e.what()));
      }
    }
  }
  return res;
}

}  // namespace gs::fit
