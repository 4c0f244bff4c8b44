// SPDX-License-Identifier: MIT
#include "core/controllers/task.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "core/controllers/hysteresis.h"
#include "core/controllers/pd.h"
#include "core/controllers/pose.h"
#include "core/controllers/pose_steered.h"
#include "core/controllers/tasks.h"

namespace gs {
namespace {

constexpr std::array<std::pair<Mode, const char*>, 12> kModes{{{Mode::mean, "mean"},
                                                               {Mode::push, "push"},
                                                               {Mode::regather, "regather"},
                                                               {Mode::orient, "orient"},
                                                               {Mode::park, "park"},
                                                               {Mode::translate, "translate"},
                                                               {Mode::approach, "approach"},
                                                               {Mode::follow, "follow"},
                                                               {Mode::translate_x, "translate-x"},
                                                               {Mode::translate_y, "translate-y"},
                                                               {Mode::reposition, "reposition"},
                                                               {Mode::done, "done"}}};

// The task's own goal, mode, target and line, before variance control.
Command task_goal(const Scenario& s, const Measurement& m, ControllerState& st) {
  const auto& c = s.controller;
  switch (c.type) {
    case ControllerType::mean:
      return mean_task(c.mean);
    case ControllerType::torque:
      return torque_task(c.torque, s.object.length_m, m);
    case ControllerType::orientation:
      return orientation_task(c.orientation, m, st);
    case ControllerType::translation:
      return translation_task(c.translation, m);
    case ControllerType::line:
      return line_task(c.line, m, st);
    case ControllerType::pose_naive:
      return alg1_naive_pose(c.pose_naive, m, st);
    case ControllerType::pose: {
      if (c.pose.variant == PoseVariant::printed) return alg2_printed(c.pose, m, st);
      const PoseWorkspace w{s.workspace.width_m, s.workspace.height_m, s.object.length_m / 2, s.physics.dt_s};
      if (c.pose.variant == PoseVariant::steered)
        return alg2_steered(c.pose, w, s.object.width_m / 2, m, st, c.hysteresis);
      return alg2_pose(c.pose, w, m, st);
    }
  }
  return {};
}

// Where variance control regathers: the corner behind the push when the task states one (Alg. 2
// with corner_rule "behind"), else the fixed corner, or by-target's second corner for targets at
// or above 90 deg.
Vec2 regather_corner(const Scenario& s, const Command& cmd, const Measurement& m) {
  const auto& h = s.controller.hysteresis;
  if (h.corner_rule == CornerRule::behind && norm(cmd.push_dir) > 0) {
    const auto& p = s.controller.pose;
    const double clear = p.variant == PoseVariant::extended && p.clear_corner ? p.corner_clear_m : 0.0;
    return alg2_regather_corner(s.workspace.width_m, s.workspace.height_m, m.object.position(), cmd.push_dir, clear);
  }
  const bool alt = h.corner_rule == CornerRule::by_target && std::isfinite(cmd.target_theta_rad) &&
                   cmd.target_theta_rad >= std::numbers::pi / 2;
  return alt ? Vec2{h.corner_alt_x_m, h.corner_alt_y_m} : Vec2{h.corner_x_m, h.corner_y_m};
}

}  // namespace

const char* to_string(Mode m) {
  for (auto& [k, n] : kModes)
    if (k == m) return n;
  return "?";
}

bool parse_mode(std::string_view s, Mode& out) {
  for (auto& [k, n] : kModes)
    if (s == n) {
      out = k;
      return true;
    }
  return false;
}

Command control(const Scenario& s, const Measurement& m, ControllerState& st) {
  const auto& c = s.controller;
  Command cmd = task_goal(s, m, st);

  // Variance control, except while parked or done (the original orientation page tested it only
  // while its target was not reached).
  const auto& h = c.hysteresis;
  // The steered Alg. 2 keeps its swarm together by its own pushes and routes (pose_steered.h).
  const bool own_gathering = c.type == ControllerType::pose && c.pose.variant == PoseVariant::steered;
  if (h.enabled && !own_gathering && cmd.mode != Mode::park && cmd.mode != Mode::done) {
    const bool reached_goal = h.reach_trigger_m > 0 && inf_distance(m.swarm.mean_m, cmd.goal_m) < h.reach_trigger_m;
    st.regather =
        next_regather(st.regather, m.swarm.var_x_m2, m.swarm.var_y_m2, h.var_max_m2, h.var_min_m2, reached_goal);
    if (st.regather) {
      cmd.goal_m = regather_corner(s, cmd, m);
      cmd.mode = Mode::regather;
    }
  } else {
    st.regather = false;
  }

  cmd.u_N = cmd.force_on ? pd_force(cmd.goal_m, m.swarm.mean_m, m.swarm.mean_velocity_mps, c.kp_N_per_m, c.kd_N_s_per_m)
                         : Vec2{};
  st.mode = cmd.mode == Mode::regather ? st.mode : cmd.mode;
  return cmd;
}

}  // namespace gs
