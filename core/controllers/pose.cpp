// SPDX-License-Identifier: MIT
#include "core/controllers/pose.h"

#include <cmath>
#include <numbers>

#include "core/controllers/line.h"
#include "core/controllers/orientation.h"
#include "core/controllers/translation.h"

namespace gs {

GoalFrame alg1_goal_frame(const PoseNaiveDef& c, Pose o) {
  GoalFrame f;
  f.ex = dir(c.theta_rad);
  f.ey = perp(f.ex);
  const Vec2 rel = o.position() - Vec2{c.x_m, c.y_m};
  f.x_m = dot(rel, f.ex);
  f.y_m = dot(rel, f.ey);
  f.theta_rad = wrap_half_pi(o.theta_rad - c.theta_rad);
  return f;
}

Mode alg1_next_stage(Mode stage, bool theta_ok, bool x_ok, bool y_ok) {
  for (int k = 0; k < 4; ++k) {
    if (stage == Mode::orient && theta_ok) stage = Mode::translate_x;                                   // line 3 ends
    else if (stage == Mode::translate_x && x_ok) stage = Mode::translate_y;                             // line 6 ends
    else if (stage == Mode::translate_y && y_ok) stage = theta_ok && x_ok ? Mode::done : Mode::orient;  // 9, 2
    else if (stage == Mode::done && !(theta_ok && x_ok && y_ok)) stage = Mode::orient;                  // line 2 again
    else break;
  }
  return stage;
}

Command alg1_naive_pose(const PoseNaiveDef& c, const Measurement& m, ControllerState& st) {
  const Pose o = m.object;
  const GoalFrame f = alg1_goal_frame(c, o);  // line 1
  if (!st.started) {
    st.mode = Mode::orient;
    st.started = true;
  }
  st.mode = alg1_next_stage(st.mode, std::abs(f.theta_rad) <= c.T_theta_rad, std::abs(f.x_m) <= c.T_x_m,
                            std::abs(f.y_m) <= c.T_y_m);
  Command cmd;
  cmd.mode = st.mode;
  cmd.target_theta_rad = o.theta_rad - f.theta_rad;  // goal_theta, the representative nearest the object's axis
  if (st.mode == Mode::orient) {                     // line 4
    cmd.goal_m = orientation_goal(o, cmd.target_theta_rad, c.k_orient_m_per_rad, c.orient_clamp_m);
  } else if (st.mode == Mode::translate_x || st.mode == Mode::translate_y) {  // lines 7 and 10
    const Vec2 axis = st.mode == Mode::translate_x ? f.ex : f.ey;
    const double e = st.mode == Mode::translate_x ? f.x_m : f.y_m;
    const Vec2 d = (e > 0 ? -1.0 : 1.0) * axis;  // push toward the goal
    cmd.goal_m = translation_goal(o, cmd.target_theta_rad, c.k_tau_m_per_rad, std::atan2(d.y, d.x), c.k_tau_clamp_m);
  } else {
    cmd.goal_m = m.swarm.mean_m;
    cmd.force_on = false;
  }
  if (c.stop_radius_m > 0 && inf_distance(o.position(), {c.x_m, c.y_m}) < c.stop_radius_m) {
    cmd.mode = Mode::done;
    cmd.force_on = false;
    cmd.goal_m = m.swarm.mean_m;
  }
  return cmd;
}

Line alg2_final_line(const PoseDef& c) {
  const double a = std::cos(c.theta_rad), b = std::sin(c.theta_rad);
  return {a, b, -a * c.x_m - b * c.y_m};
}

Line alg2_auxiliary_line(const PoseDef& c, Vec2 P) {
  const double tt = c.theta_rad + std::numbers::pi / 2;
  const double a = std::cos(tt), b = std::sin(tt);
  return {a, b, -a * P.x - b * P.y};
}

bool alg2_done(const PoseDef& c, Pose o, bool was_done) {
  const double slack = was_done ? 2.0 : 1.0;
  const bool angle_ok = std::abs(wrap_half_pi(o.theta_rad - c.theta_rad)) <= slack * c.T_theta_rad;
  return c.stop_radius_m > 0 && angle_ok && inf_distance(o.position(), {c.x_m, c.y_m}) < slack * c.stop_radius_m;
}

Vec2 alg2_regather_corner(double W, double H, Vec2 O, Vec2 push_dir) {
  Vec2 best{0.0, 0.0};
  for (Vec2 k : {Vec2{0.0, 0.0}, Vec2{W, 0.0}, Vec2{0.0, H}, Vec2{W, H}})
    if (dot(k - O, push_dir) < dot(best - O, push_dir)) best = k;
  return best;
}

Command alg2_pose(const PoseDef& c, const Measurement& m, ControllerState& st) {
  const Pose o = m.object;
  const Vec2 G{c.x_m, c.y_m}, O = o.position();
  const Line final_line = alg2_final_line(c);              // lines 1-3
  const Vec2 P = nearest_point(final_line, O);             // lines 5-6
  if (st.phase == 0 && norm(P - O) < c.C_m) st.phase = 1;  // lines 12-13
  // Line 11 on the auxiliary line toward P, or line 14 on the final line toward G.
  const Line l = st.phase == 0 ? alg2_auxiliary_line(c, P) : final_line;  // lines 7-10
  const Vec2 toward = st.phase == 0 ? P : G;
  const double target = perpendicular_angle(l, o.theta_rad);
  const double err = std::abs(wrap_half_pi(o.theta_rad - target));
  if (!st.orienting && err > c.orient_enter_rad) st.orienting = true;
  if (st.orienting && err < c.orient_exit_rad) st.orienting = false;
  Command cmd;
  cmd.target_theta_rad = target;
  cmd.has_line = true;
  cmd.line = l;
  const Vec2 d = toward - O;
  const double push = norm(d) > 1e-9 ? std::atan2(d.y, d.x) : c.theta_rad;
  cmd.push_dir = dir(push);
  if (st.orienting) {
    cmd.goal_m = orientation_goal_sided(o, target, m.swarm.mean_m, c.k_orient_m_per_rad, c.orient_clamp_m);
    cmd.mode = Mode::orient;
  } else {
    cmd.goal_m = translation_goal(o, target, c.k_tau_m_per_rad, push, c.k_tau_clamp_m);
    cmd.mode = st.phase == 0 ? Mode::approach : Mode::follow;
  }
  if (alg2_done(c, o, st.mode == Mode::done)) {
    cmd.mode = Mode::done;
    cmd.force_on = false;
    cmd.goal_m = m.swarm.mean_m;
  }
  return cmd;
}

}  // namespace gs
