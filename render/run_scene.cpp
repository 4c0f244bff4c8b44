// SPDX-License-Identifier: MIT
#include "render/run_scene.h"

#include <fmt/format.h>

#include <cmath>

#include "core/geometry.h"

namespace gs::render {

void Trails::add(const FrameRecord& r, long every_steps) {
  if (r.step <= last_step_) return;  // fed twice (e.g. a replay that restarts): keep the first
  if (every_steps <= 0 || r.step % every_steps != 0) return;
  mean_.push_back({r.mean_x_m, r.mean_y_m});
  object_.push_back({r.object_x_m, r.object_y_m});
  last_step_ = r.step;
}

void Trails::clear() {
  mean_.clear();
  object_.clear();
  last_step_ = -1;
}

Scene build_scene(const SceneGeometry& g, const FrameRecord& r, std::span<const RobotSample> robots,
                  const Trails& trails) {
  Scene s;
  s.workspace_width_m = g.workspace_width_m;
  s.workspace_height_m = g.workspace_height_m;
  s.wall_thickness_m = g.wall_thickness_m;

  s.object.kind = g.object_kind;
  s.object.centre_m = {r.object_x_m, r.object_y_m};
  s.object.length_m = g.object_length_m;
  s.object.width_m = g.object_width_m;
  s.object.theta_rad = r.object_theta_rad;
  s.object.pivot_m = g.pivot_m;
  s.object.pivot_radius_m = g.pivot_radius_m;

  s.robots.reserve(robots.size());
  for (const RobotSample& rb : robots) s.robots.push_back({rb.x_m, rb.y_m, g.robot_radius_m, rb.contact});

  SwarmStats st;
  st.mean_m = {r.mean_x_m, r.mean_y_m};
  st.var_x_m2 = r.var_x_m2;
  st.var_y_m2 = r.var_y_m2;
  st.cov_xy_m2 = r.cov_xy_m2;
  s.swarm = st;
  s.goal_m = Vec2{r.goal_x_m, r.goal_y_m};
  s.input_N = Vec2{r.u_x_N, r.u_y_N};

  // The target pose: the original simulations drew it as a green rectangle of 2.1 h_L x 2.1 h_W.
  // Pose tasks have a target position; orientation tasks show the target angle on the object.
  if (r.target_theta_rad && g.object_kind != ObjectKind::none) {
    TargetPose tp;
    tp.centre_m = g.target_position_m ? *g.target_position_m : Vec2{r.object_x_m, r.object_y_m};
    tp.theta_rad = *r.target_theta_rad;
    tp.length_m = 1.05 * g.object_length_m;
    tp.width_m = 1.05 * g.object_width_m;
    s.target_pose = tp;
  }
  s.target_line = r.line;
  s.mean_trail_m = trails.mean();
  s.object_trail_m = trails.object();

  const double u = std::hypot(r.u_x_N, r.u_y_N);
  std::string l1 = fmt::format("{}   t = {:.3f} s   step {}   mode: {}", g.scenario_name, r.t_s, r.step, r.mode);
  std::string l2 = fmt::format("object ({:.2f}, {:.2f}) m  \u03b8 = {:.1f}\u00b0", r.object_x_m, r.object_y_m,
                               deg(r.object_theta_rad));
  if (r.target_theta_rad) l2 += fmt::format("  target \u03b8* = {:.1f}\u00b0", deg(*r.target_theta_rad));
  l2 += fmt::format(
      "   n_contact = {}   |u| = {:.1f} N   \u03c4 input = {:.2f} N\u00b7m   \u03c4 contact = {:.2f} N\u00b7m",
      r.n_contact, u, r.torque_input_Nm, r.torque_contact_Nm);
  s.overlay_lines = {std::move(l1), std::move(l2)};
  return s;
}

}  // namespace gs::render
