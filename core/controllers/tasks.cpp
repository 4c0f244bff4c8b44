// SPDX-License-Identifier: MIT
#include "core/controllers/tasks.h"

#include <cmath>
#include <numbers>

#include "core/controllers/orientation.h"
#include "core/controllers/torque.h"
#include "core/controllers/translation.h"

namespace gs {

Command mean_task(const MeanDef& c) {
  Command cmd;
  cmd.goal_m = {c.goal_x_m, c.goal_y_m};
  cmd.mode = Mode::mean;
  return cmd;
}

Command torque_task(const TorqueDef& c, double L, const Measurement& m) {
  const Pose o = m.object;
  Command cmd;
  cmd.goal_m = c.law == TorqueLaw::original ? torque_goal_original(o.position(), o.theta_rad, L, c.C * L)
                                            : torque_goal(m.pivot_m, o.theta_rad, c.C * L);
  cmd.mode = Mode::push;
  return cmd;
}

Command orientation_task(const OrientationDef& c, const Measurement& m, ControllerState& st) {
  const Pose o = m.object;
  Command cmd;
  const auto n = c.targets_rad.size();
  const std::size_t idx = c.target_every_steps > 0 ? std::size_t(m.step / c.target_every_steps) % n : 0;
  if (idx != st.target_index) {
    st.target_index = idx;
    st.reached = false;
  }
  const double target = c.targets_rad[idx];
  cmd.target_theta_rad = target;
  if (std::abs(o.theta_rad - target) < c.reached_tol_rad && c.park_when_reached) st.reached = true;
  if (st.reached) {
    cmd.goal_m = target < std::numbers::pi / 2 ? Vec2{c.park_x_m, c.park_y_m} : Vec2{c.park_alt_x_m, c.park_alt_y_m};
    cmd.mode = Mode::park;
  } else {
    cmd.goal_m = c.law == OrientationLaw::fixed_point
                     ? orientation_goal_fixed_point(o, target, c.fixed_point_along_m, c.fixed_point_across_m)
                     : orientation_goal(o, target, c.k_orient_m_per_rad, c.orient_clamp_m);
    cmd.mode = Mode::orient;
  }
  return cmd;
}

Command translation_task(const TranslationDef& c, const Measurement& m) {
  Command cmd;
  cmd.goal_m = translation_goal(m.object, c.goal_theta_rad, c.k_tau_m_per_rad, c.push_dir_rad, c.k_tau_clamp_m);
  cmd.target_theta_rad = c.goal_theta_rad;
  cmd.mode = Mode::translate;
  return cmd;
}

Command line_task(const LineDef& c, const Measurement& m, ControllerState& st) {
  const Pose o = m.object;
  const Line l{c.a, c.b, c.c};
  const bool original = c.law == LineLaw::original;
  if (original && st.phase == 0 && inf_distance(o.position(), nearest_point(l, o.position())) < c.approach_tol_m)
    st.phase = 1;
  if (!original) st.phase = 1;
  const double target = st.phase == 0 ? c.approach_theta_rad : perpendicular_angle(l, o.theta_rad);
  Command cmd;
  cmd.goal_m = original ? line_goal_original(o, l, target, c.k_line, c.k_tau_m_per_rad, c.clamp_m)
                        : line_goal_paper(o, l, target, c.k_line, c.k_tau_m_per_rad);
  cmd.target_theta_rad = target;
  cmd.has_line = true;
  cmd.line = l;
  cmd.mode = st.phase == 0 ? Mode::approach : Mode::follow;
  return cmd;
}

}  // namespace gs
