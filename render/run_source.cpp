// SPDX-License-Identifier: MIT
#include "render/run_source.h"

#include <cmath>
#include <numeric>

namespace gs::render {

SceneGeometry scene_geometry(const gs::Scenario& s) {
  SceneGeometry g;
  g.scenario_name = s.name;
  g.controller = gs::to_string(s.controller.type);
  g.workspace_width_m = s.workspace.width_m;
  g.workspace_height_m = s.workspace.height_m;
  g.wall_thickness_m = s.workspace.wall_inset_m;
  g.robot_radius_m = s.robots.radius_m;
  g.robot_count = s.robots.count;
  switch (s.object.kind) {
    case gs::ObjectKind::none:
      g.object_kind = ObjectKind::none;
      break;
    case gs::ObjectKind::rectangle:
      g.object_kind = ObjectKind::rectangle;
      break;
    case gs::ObjectKind::door:
      g.object_kind = ObjectKind::door;
      break;
  }
  g.object_length_m = s.object.length_m;
  g.object_width_m = s.object.width_m;
  if (g.object_kind == ObjectKind::door) {
    g.pivot_m = {s.object.pivot_x_m, s.object.pivot_y_m};
    g.pivot_radius_m = s.object.pivot_radius_m;
  }
  if (const auto goal = gs::goal_pose(s.controller)) g.target_position_m = Vec2{goal->x_m, goal->y_m};
  g.trail_every_steps = std::lcm(static_cast<long>(std::max(1, s.run.log_every)), 10L);
  return g;
}

FrameRecord frame_record(const gs::TrajectoryRow& r) {
  FrameRecord f;
  f.step = r.step;
  f.t_s = r.t_s;
  f.mode = gs::to_string(r.mode);
  f.object_x_m = r.object.x_m;
  f.object_y_m = r.object.y_m;
  f.object_theta_rad = r.object.theta_rad;
  f.mean_x_m = r.swarm.mean_m.x;
  f.mean_y_m = r.swarm.mean_m.y;
  f.var_x_m2 = r.swarm.var_x_m2;
  f.var_y_m2 = r.swarm.var_y_m2;
  f.cov_xy_m2 = r.swarm.cov_xy_m2;
  f.goal_x_m = r.goal_m.x;
  f.goal_y_m = r.goal_m.y;
  f.u_x_N = r.u_N.x;
  f.u_y_N = r.u_N.y;
  f.n_contact = r.n_contact;
  f.torque_input_Nm = r.torque_input_Nm;
  f.torque_contact_Nm = r.torque_contact_Nm;
  if (!std::isnan(r.target_theta_rad)) f.target_theta_rad = r.target_theta_rad;
  if (r.has_line) f.line = TargetLine{r.line.a, r.line.b, r.line.c};
  f.light_mask = r.light_mask;
  return f;
}

std::vector<RobotSample> robot_samples(const gs::World& w) {
  const auto pos = w.robot_positions();
  const auto rho = w.contact_set();
  std::vector<RobotSample> out(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) out[i] = {pos[i].x, pos[i].y, i < rho.size() && rho[i] != 0};
  return out;
}

}  // namespace gs::render
