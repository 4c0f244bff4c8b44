// SPDX-License-Identifier: MIT
#include "fit/push_windows.h"

#include <algorithm>
#include <cmath>

#include "core/world.h"

namespace gs::fit::detail {
namespace {

// The mean object pose over the samples in [ta, tb]; false when there are none.
bool mean_pose(const std::vector<ObjectSample>& ob, double ta, double tb, Pose& m) {
  long n = 0;
  m = {};
  for (const auto& o : ob)
    if (o.t_s >= ta - 1e-9 && o.t_s <= tb + 1e-9) m.x_m += o.x_m, m.y_m += o.y_m, m.theta_rad += o.theta_rad, ++n;
  if (n == 0) return false;
  m.x_m /= double(n), m.y_m /= double(n), m.theta_rad /= double(n);
  return true;
}

// Whether the object moved at least min_push_m (displacement plus half_l times the turn) between
// t_count (the window's start plus the settling time) and t1. From the mean poses of the first
// and last second of that span, not from two single samples: with tracking noise, single samples
// let through windows in which nothing pushed (the cost is flat in mu there, above the friction
// that holds the object).
bool object_moved(const std::vector<ObjectSample>& ob, double t_count, double t1, double half_l, double min_push_m) {
  const double avg_s = std::min(1.0, 0.5 * (t1 - t_count));
  Pose ma, mb;
  if (!mean_pose(ob, t_count, t_count + avg_s, ma) || !mean_pose(ob, t1 - avg_s, t1, mb)) return false;
  return std::hypot(mb.x_m - ma.x_m, mb.y_m - ma.y_m) + half_l * std::abs(mb.theta_rad - ma.theta_rad) >= min_push_m;
}

// The recorded object samples that the window's residuals compare with: those after t0 + settle_s,
// and the pose at t0 + settle_s that their displacements are measured from.
void add_recorded_object(const std::vector<ObjectSample>& ob, double settle_s, PushWindow& w) {
  object_at(ob, w.t0 + settle_s, w.rec_settle);
  for (const auto& o : ob)
    if (o.t_s > w.t0 + settle_s + 1e-9 && o.t_s <= w.t1 + 1e-9) {
      w.t_rec.push_back(o.t_s);
      w.rec.push_back({o.x_m, o.y_m, o.theta_rad});
    }
}

// The robots to replay, with their recorded positions and velocities at t0: only those that can
// take part in the push, i.e. linked to the object by a chain of gaps each shorter than two
// robots' travel in the window (twice the fitted speed times the window's length, for margin).
// Box2D solves bodies out of contact with the object's island separately, so the others cannot
// affect it; they only cost time.
void add_pushing_robots(const std::map<int, Track>& tracks, const WindowReplay& rp, double window_s, PushWindow& w) {
  std::vector<Vec2> starts, vels;
  for (const auto& [id, tr] : tracks) {
    Vec2 p;
    if (!track_at(tr, w.t0, 0.5, p)) continue;
    starts.push_back(p);
    vels.push_back(track_velocity(tr, w.t0, 0.5));
  }
  const Scenario& s = rp.sc;
  const double link = 2 * 2 * s.kilobot.speed_mps * window_s, rr = s.robots.radius_m;
  std::vector<char> in(starts.size(), 0);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < starts.size(); ++i)
    if (rect_distance(w.obj0, rp.half_l, s.object.width_m / 2, starts[i]) - rr < link) in[i] = 1, queue.push_back(i);
  while (!queue.empty()) {
    const std::size_t i = queue.back();
    queue.pop_back();
    for (std::size_t j = 0; j < starts.size(); ++j)
      if (!in[j] && norm(starts[j] - starts[i]) - 2 * rr < link) in[j] = 1, queue.push_back(j);
  }
  for (std::size_t i = 0; i < starts.size(); ++i)
    if (in[i]) {
      w.starts.push_back(starts[i]);
      w.vels.push_back(vels[i]);
    }
}

// The lights in force at t0 and every recorded change inside the window.
void add_lights(const std::vector<LightChange>& lights, PushWindow& w) {
  w.lights.push_back({w.t0, mask_at(lights, w.t0)});
  for (const auto& l : lights)
    if (l.t_s > w.t0 && l.t_s < w.t1) w.lights.push_back({l.t_s, l.mask});
}

}  // namespace

void WindowReplay::run(const PushWindow& w, double mu, double* r, std::vector<Pose>* sim) const {
  Scenario s = sc;
  s.physics.object_ground_friction = mu;
  s.object.x_m = w.obj0.x_m;
  s.object.y_m = w.obj0.y_m;
  s.object.theta_rad = w.obj0.theta_rad;
  // The lights at t0 from the first control step on (a one-mask program), later changes by
  // override, set before the step whose control applies them (as in the recorded run).
  s.kilobot.program_masks = {double(w.lights.front().second)};
  s.kilobot.program_period_s = 1e6;
  World world(s, w.starts, w.vels);
  const double dt = s.physics.dt_s;
  std::size_t li = 1, k = 0;
  auto apply = [&] {
    while (li < w.lights.size() && w.lights[li].first <= w.t0 + world.time_s() + dt + 1e-9) {
      world.set_light_override(int(w.lights[li].second));
      ++li;
    }
  };
  Pose settle{};
  bool have_settle = false;
  const long steps = std::lround((w.t1 - w.t0) / dt);
  for (long st = 0; st <= steps; ++st) {
    const double t = w.t0 + world.time_s();
    if (!have_settle && t >= w.t0 + settle_s - 0.5 * dt) {
      settle = world.measurement().object;
      have_settle = true;
    }
    while (k < w.t_rec.size() && w.t_rec[k] <= t + 0.5 * dt) {
      const Pose p = world.measurement().object;
      r[3 * k] = (p.x_m - settle.x_m) - (w.rec[k].x_m - w.rec_settle.x_m);
      r[3 * k + 1] = (p.y_m - settle.y_m) - (w.rec[k].y_m - w.rec_settle.y_m);
      r[3 * k + 2] = half_l * ((p.theta_rad - settle.theta_rad) - (w.rec[k].theta_rad - w.rec_settle.theta_rad));
      if (sim) sim->push_back(p);
      ++k;
    }
    if (st == steps) break;
    apply();
    world.step();
  }
  for (; k < w.t_rec.size(); ++k) r[3 * k] = r[3 * k + 1] = r[3 * k + 2] = 0;
  // Project out each component's offset: the recorded reference pose is one noisy sample.
  const std::size_t n = w.t_rec.size();
  for (int c = 0; c < 3; ++c) {
    double m = 0;
    for (std::size_t j = 0; j < n; ++j) m += r[3 * j + c];
    m /= double(n);
    for (std::size_t j = 0; j < n; ++j) r[3 * j + c] -= m;
  }
}

WindowReplay window_replay(const Recording& rec, const Scenario& base, const Calibration& cal, double settle_s) {
  WindowReplay rp;
  rp.sc = base;
  auto& s = rp.sc;
  use_recorded_rig(rec, s);
  s.physics.object_contact = ObjectContact::coulomb;
  s.kilobot.speed_mps = *cal.speed_mps.value;
  s.kilobot.response_time_s = *cal.response_time_s.value;
  s.kilobot.heading_noise_rad = 0;
  s.kilobot.program_masks.clear();
  s.noise.brownian_force_N = 0;
  rp.half_l = s.object.length_m / 2;
  rp.settle_s = settle_s;
  return rp;
}

std::vector<PushWindow> pushing_windows(const Recording& rec, const std::map<int, Track>& tracks,
                                        const WindowReplay& rp, const FitOptions& opt) {
  std::vector<PushWindow> wins;
  const double t_first = rec.object.front().t_s, t_last = rec.object.back().t_s;
  for (double t0 = t_first; t0 + opt.push_window_s <= t_last + 1e-9; t0 += opt.push_window_s) {
    PushWindow w;
    w.t0 = t0;
    w.t1 = t0 + opt.push_window_s;
    if (!object_moved(rec.object, w.t0 + opt.settle_s, w.t1, rp.half_l, opt.min_push_m)) continue;
    object_at(rec.object, w.t0, w.obj0);
    add_recorded_object(rec.object, opt.settle_s, w);
    add_pushing_robots(tracks, rp, opt.push_window_s, w);
    add_lights(rec.lights, w);
    if (w.t_rec.size() < 3 || w.starts.empty()) continue;
    wins.push_back(std::move(w));
  }
  return wins;
}

}  // namespace gs::fit::detail
