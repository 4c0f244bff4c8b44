// SPDX-License-Identifier: MIT
#include "fit/tracks.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace gs::fit::detail {

// The simulator set up as the recording's rig: its table as the workspace (no inset), its lights,
// robot radius and object size, kilobots driven by the lights with damped dynamics.
void use_recorded_rig(const Recording& rec, Scenario& s) {
  s.workspace.width_m = rec.rig.rig.table_width_m;
  s.workspace.height_m = rec.rig.rig.table_height_m;
  s.workspace.wall_inset_m = 0;
  s.rig = rec.rig.rig;
  s.robots.radius_m = rec.rig.robot_radius_m;
  if (rec.rig.object_length_m > 0) {
    s.object.length_m = rec.rig.object_length_m;
    s.object.width_m = rec.rig.object_width_m;
  }
  s.physics.input = RobotInput::lights;
  s.physics.robot_dynamics = RobotDynamics::damped;
}

// The cleaned tracks: detections per id in time order, gross outliers dropped (a detection far
// from the median of its +-5 neighbours).
std::map<int, Track> clean_tracks(const Recording& rec, double outlier_m) {
  std::map<int, Track> raw;
  for (const auto& d : rec.robots) {
    auto& tr = raw[d.id];
    tr.t.push_back(d.t_s);
    tr.x.push_back(d.x_m);
    tr.y.push_back(d.y_m);
  }
  std::map<int, Track> out;
  std::vector<double> bx, by;
  for (auto& [id, tr] : raw) {
    const long n = long(tr.t.size());
    Track& c = out[id];
    for (long k = 0; k < n; ++k) {
      bx.clear();
      by.clear();
      for (long j = std::max(0L, k - 5); j <= std::min(n - 1, k + 5); ++j)
        if (j != k) {
          bx.push_back(tr.x[std::size_t(j)]);
          by.push_back(tr.y[std::size_t(j)]);
        }
      bool keep = true;
      if (bx.size() >= 4) {
        auto med = [](std::vector<double>& v) {
          std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
          return v[v.size() / 2];
        };
        const double mx = med(bx), my = med(by);
        keep = std::hypot(tr.x[std::size_t(k)] - mx, tr.y[std::size_t(k)] - my) <= outlier_m;
      }
      if (!keep) continue;
      c.t.push_back(tr.t[std::size_t(k)]);
      c.x.push_back(tr.x[std::size_t(k)]);
      c.y.push_back(tr.y[std::size_t(k)]);
    }
  }
  return out;
}

// Position of a track at time t by linear interpolation, if a sample lies within max_gap_s.
bool track_at(const Track& tr, double t, double max_gap_s, Vec2& p) {
  if (tr.t.empty()) return false;
  auto it = std::lower_bound(tr.t.begin(), tr.t.end(), t);
  const std::size_t k = std::size_t(it - tr.t.begin());
  if (k == tr.t.size()) {
    if (t - tr.t.back() > max_gap_s) return false;
    p = {tr.x.back(), tr.y.back()};
    return true;
  }
  if (k == 0 || tr.t[k] == t) {
    if (tr.t[k] - t > max_gap_s) return false;
    p = {tr.x[k], tr.y[k]};
    return true;
  }
  const double t0 = tr.t[k - 1], t1 = tr.t[k];
  if (std::min(t - t0, t1 - t) > max_gap_s) return false;
  const double f = (t - t0) / (t1 - t0);
  p = {tr.x[k - 1] + f * (tr.x[k] - tr.x[k - 1]), tr.y[k - 1] + f * (tr.y[k] - tr.y[k - 1])};
  return true;
}

bool object_at(const std::vector<ObjectSample>& ob, double t, Pose& p) {
  if (ob.empty()) return false;
  auto it = std::lower_bound(ob.begin(), ob.end(), t, [](const ObjectSample& o, double v) { return o.t_s < v; });
  std::size_t k = std::size_t(it - ob.begin());
  if (k == ob.size()) k = ob.size() - 1;
  if (k > 0 && it != ob.end() && it->t_s != t) {
    const auto &a = ob[k - 1], &b = ob[k];
    const double f = (t - a.t_s) / (b.t_s - a.t_s);
    p = {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m), a.theta_rad + f * (b.theta_rad - a.theta_rad)};
    return true;
  }
  p = {ob[k].x_m, ob[k].y_m, ob[k].theta_rad};
  return true;
}

double rect_distance(Pose o, double half_l, double half_w, Vec2 p) {
  const Vec2 d = p - o.position();
  const double c = std::cos(o.theta_rad), s = std::sin(o.theta_rad);
  const double u = std::abs(c * d.x + s * d.y) - half_l, v = std::abs(-s * d.x + c * d.y) - half_w;
  return std::hypot(std::max(u, 0.0), std::max(v, 0.0)) + std::min(std::max(u, v), 0.0);
}

void check_light_log(const Recording& rec) {
  if (rec.robots.empty()) return;
  const double t_last = rec.robots.back().t_s;
  const double slack = 1.5 / (rec.rig.camera_hz > 0 ? rec.rig.camera_hz : 10.0);
  for (std::size_t i = 0; i < rec.lights.size(); ++i)
    if (rec.lights[i].t_s > t_last + slack) {
      const auto& l = rec.lights[i];
      throw Error(fmt::format(
          "{}: the change at t_s={} is after the tracker's last frame (robots.csv, t_s={}): the light log and the "
          "tracker do not cover the same run",
          l.line > 0 ? fmt::format("lights.csv:{}", l.line) : fmt::format("lights.csv, row {}", i + 1), l.t_s, t_last));
    }
}

Recording cut_recording(const Recording& rec, double t0_s, double t1_s) {
  Recording out;
  out.rig = rec.rig;
  out.has_theta = rec.has_theta;
  out.has_frame = rec.has_frame;
  for (const auto& d : rec.robots)
    if (d.t_s >= t0_s - 1e-9 && d.t_s <= t1_s + 1e-9) out.robots.push_back(d);
  for (const auto& o : rec.object)
    if (o.t_s >= t0_s - 1e-9 && o.t_s <= t1_s + 1e-9) out.object.push_back(o);
  if (!rec.lights.empty()) out.lights.push_back({t0_s, mask_at(rec.lights, t0_s)});
  for (const auto& l : rec.lights)
    if (l.t_s > t0_s && l.t_s <= t1_s + 1e-9) out.lights.push_back(l);
  return out;
}

unsigned mask_at(const std::vector<LightChange>& l, double t) {
  unsigned m = 0;
  for (const auto& c : l) {
    if (c.t_s > t) break;
    m = c.mask;
  }
  return m;
}

// Velocity by a least-squares line through the samples within +-half_s of t.
Vec2 track_velocity(const Track& tr, double t, double half_s) {
  auto lo = std::lower_bound(tr.t.begin(), tr.t.end(), t - half_s);
  auto hi = std::upper_bound(tr.t.begin(), tr.t.end(), t + half_s);
  const std::size_t a = std::size_t(lo - tr.t.begin()), b = std::size_t(hi - tr.t.begin());
  if (b < a + 3) return {};
  double mt = 0, mx = 0, my = 0;
  for (std::size_t k = a; k < b; ++k) mt += tr.t[k], mx += tr.x[k], my += tr.y[k];
  const double n = double(b - a);
  mt /= n, mx /= n, my /= n;
  double stt = 0, stx = 0, sty = 0;
  for (std::size_t k = a; k < b; ++k) {
    stt += (tr.t[k] - mt) * (tr.t[k] - mt);
    stx += (tr.t[k] - mt) * (tr.x[k] - mx);
    sty += (tr.t[k] - mt) * (tr.y[k] - my);
  }
  return stt > 0 ? Vec2{stx / stt, sty / stt} : Vec2{};
}

}  // namespace gs::fit::detail
