// SPDX-License-Identifier: MIT
#include "core/sanity.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/world.h"

namespace gs {
namespace {

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// Distance (m) by which p lies beyond the free region [inset, W - inset] x [inset, H - inset];
// 0 inside. NaN is handled by the caller.
double beyond(const WorkspaceDef& w, Vec2 p) {
  const double lo = w.wall_inset_m, hx = w.width_m - w.wall_inset_m, hy = w.height_m - w.wall_inset_m;
  return std::max({lo - p.x, p.x - hx, lo - p.y, p.y - hy, 0.0});
}

}  // namespace

double robot_escape_margin_m(const Scenario& s) { return 2.0 * s.robots.radius_m; }
double object_escape_margin_m(const Scenario& s) { return 0.5 * s.object.width_m; }

void check_bodies(const Scenario& s, const BodyStates& b) {
  auto fail = [&](const std::string& body, const std::string& what) {
    throw SimulationError(fmt::format("step {} (t = {} s): {}: {}; the simulation is unstable, stopped before writing "
                                      "anything (try a smaller physics.dt_s, smaller gains or fewer robots)",
                                      b.step, b.t_s, body, what),
                          b.step, body);
  };
  const double rm = robot_escape_margin_m(s);
  for (std::size_t i = 0; i < b.robot_positions_m.size(); ++i) {
    const Vec2 p = b.robot_positions_m[i];
    if (!finite(p)) fail(fmt::format("robot {}", i), fmt::format("position is not finite ({}, {}) m", p.x, p.y));
    const double d = beyond(s.workspace, p);
    if (d > rm)
      fail(fmt::format("robot {}", i),
           fmt::format("left the workspace: centre at ({}, {}) m is {:.3g} m beyond the walls' inner faces "
                       "(allowed: {} m, one robot diameter)",
                       p.x, p.y, d, rm));
  }
  if (b.has_object) {
    const Pose& o = b.object;
    if (!std::isfinite(o.x_m) || !std::isfinite(o.y_m) || !std::isfinite(o.theta_rad))
      fail("object", fmt::format("pose is not finite (x {} m, y {} m, theta {} rad)", o.x_m, o.y_m, o.theta_rad));
    const double d = beyond(s.workspace, o.position());
    if (d > object_escape_margin_m(s))
      fail("object", fmt::format("left the workspace: centre at ({}, {}) m is {:.3g} m beyond the walls' inner "
                                 "faces (allowed: {} m, half its width)",
                                 o.x_m, o.y_m, d, object_escape_margin_m(s)));
  }
  if (!finite(b.mean_velocity_mps))
    fail("swarm",
         fmt::format("mean velocity is not finite ({}, {}) m/s", b.mean_velocity_mps.x, b.mean_velocity_mps.y));
  if (!finite(b.u_N)) fail("controller", fmt::format("input u is not finite ({}, {}) N", b.u_N.x, b.u_N.y));
}

void check_world(const World& w) {
  const auto& m = w.measurement();
  BodyStates b;
  b.step = w.step_index();
  b.t_s = w.time_s();
  b.robot_positions_m = w.robot_positions();
  b.has_object = m.has_object;
  b.object = m.object;
  b.mean_velocity_mps = m.swarm.mean_velocity_mps;
  b.u_N = w.command().u_N;
  check_bodies(w.scenario(), b);
}

}  // namespace gs
