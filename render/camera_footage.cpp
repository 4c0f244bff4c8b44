// SPDX-License-Identifier: MIT
#include "render/camera_footage.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace gs::render {
namespace {
constexpr double kSameTime_s = 1e-6;
}

CameraFootage::CameraFootage(const RunData& run, const gs::Scenario& sc, double fps, double start_s, double duration_s)
    : run_(run), fps_(fps) {
  if (!(fps > 0 && fps <= 1000)) throw Error("camera footage: the frame rate must be in (0, 1000] frames/s");
  if (!(start_s >= 0)) throw Error("camera footage: the start must be >= 0 s");
  geometry_.rig = sc.rig;
  geometry_.robot_radius_m = sc.robots.radius_m;
  if (sc.object.kind != gs::ObjectKind::none) {
    geometry_.object_length_m = sc.object.length_m;
    geometry_.object_width_m = sc.object.width_m;
  }
  if (sc.object.kind == gs::ObjectKind::door) {
    geometry_.pivot_m = {sc.object.pivot_x_m, sc.object.pivot_y_m};
    geometry_.pivot_radius_m = sc.object.pivot_radius_m;
  }
  t0_ = run.snapshots.front().t_s + start_s;
  const double t_end = run.snapshots.back().t_s;
  const double t_stop = duration_s >= 0 ? t0_ + duration_s : 1e300;
  while (time_s(frames_) <= t_end + kSameTime_s && time_s(frames_) < t_stop - kSameTime_s) ++frames_;
  if (frames_ == 0) throw Error(run.dir + ": no camera frame in the chosen time span (after the last snapshot)");
  for (long k = 0; k < frames_; ++k) {
    std::size_t s;
    if (!exact(time_s(k), s)) ++interpolated_;
  }
}

bool CameraFootage::exact(double t, std::size_t& snap) const {
  const auto& sn = run_.snapshots;
  auto it = std::lower_bound(sn.begin(), sn.end(), t - kSameTime_s,
                             [](const RobotSnapshot& a, double v) { return a.t_s < v; });
  if (it == sn.end()) it = sn.end() - 1;
  snap = std::size_t(it - sn.begin());
  return std::abs(it->t_s - t) <= kSameTime_s;
}

CameraScene CameraFootage::scene(long k, bool* interpolated) const {
  const double t = time_s(k);
  CameraScene s;
  s.frame_index = k;
  std::size_t i;
  const bool is_exact = exact(t, i);
  if (interpolated) *interpolated = !is_exact;
  const auto& sn = run_.snapshots;
  if (is_exact || i == 0) {
    for (const auto& r : sn[i].robots) s.robots_m.push_back({r.x_m, r.y_m});
  } else {
    const auto &a = sn[i - 1], &b = sn[i];
    const double w = (t - a.t_s) / (b.t_s - a.t_s);
    for (std::size_t j = 0; j < a.robots.size(); ++j)
      s.robots_m.push_back({a.robots[j].x_m + w * (b.robots[j].x_m - a.robots[j].x_m),
                            a.robots[j].y_m + w * (b.robots[j].y_m - a.robots[j].y_m)});
  }
  // The trajectory row at or before t, and the next one for the object's pose.
  const auto& rows = run_.rows;
  auto it = std::upper_bound(rows.begin(), rows.end(), t + kSameTime_s,
                             [](double v, const FrameRecord& r) { return v < r.t_s; });
  const std::size_t r0 = it == rows.begin() ? 0 : std::size_t(it - rows.begin()) - 1;
  const FrameRecord& a = rows[r0];
  s.light_mask = a.light_mask > 0 ? unsigned(a.light_mask) : 0u;
  s.object_kind = run_.geometry.object_kind == ObjectKind::door        ? gs::ObjectKind::door
                  : run_.geometry.object_kind == ObjectKind::rectangle ? gs::ObjectKind::rectangle
                                                                       : gs::ObjectKind::none;
  s.has_object = s.object_kind != gs::ObjectKind::none;
  s.object_m = {a.object_x_m, a.object_y_m};
  s.object_theta_rad = a.object_theta_rad;
  if (r0 + 1 < rows.size() && std::abs(a.t_s - t) > kSameTime_s) {
    const FrameRecord& b = rows[r0 + 1];
    const double w = std::clamp((t - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
    s.object_m = {a.object_x_m + w * (b.object_x_m - a.object_x_m), a.object_y_m + w * (b.object_y_m - a.object_y_m)};
    s.object_theta_rad = a.object_theta_rad + w * (b.object_theta_rad - a.object_theta_rad);
  }
  return s;
}

}  // namespace gs::render
