// SPDX-License-Identifier: MIT
#include "core/controllers/task.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "core/controllers/hysteresis.h"
#include "core/controllers/orientation.h"
#include "core/controllers/pd.h"
#include "core/controllers/torque.h"
#include "core/controllers/translation.h"

namespace gs {
namespace {

constexpr std::array<std::pair<Mode, const char*>, 11> kModes{{{Mode::mean, "mean"},
                                                               {Mode::push, "push"},
                                                               {Mode::regather, "regather"},
                                                               {Mode::orient, "orient"},
                                                               {Mode::park, "park"},
                                                               {Mode::translate, "translate"},
                                                               {Mode::approach, "approach"},
                                                               {Mode::follow, "follow"},
                                                               {Mode::translate_x, "translate-x"},
                                                               {Mode::translate_y, "translate-y"},
                                                               {Mode::done, "done"}}};

double inf_dist(Vec2 a, Vec2 b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)); }

Vec2 line_goal(const ControllerDef& c, Pose o, const Line& l, double target) {
  if (c.line_law == "original")
    return line_goal_original(o, l, target, c.k_line, c.k_line_tau_m_per_rad, c.line_clamp_m);
  return line_goal_paper(o, l, target, c.k_line, c.k_line_tau_m_per_rad);
}

Vec2 orient_goal(const ControllerDef& c, Pose o, double target) {
  if (c.orientation_law == "fixed-point")
    return orientation_goal_fixed_point(o, target, c.fixed_point_along_m, c.fixed_point_across_m);
  return orientation_goal(o, target, c.k_orient_m_per_rad, c.orient_clamp_m);
}

// The task's own goal, mode, target and line, before variance control.
Command task_goal(const Scenario& s, const Measurement& m, ControllerState& st) {
  const auto& c = s.controller;
  const Pose o = m.object;
  Command cmd;
  switch (c.type) {
    case ControllerType::mean:
      cmd.goal_m = {c.goal_x_m, c.goal_y_m};
      cmd.mode = Mode::mean;
      break;

    case ControllerType::torque: {
      const double L = s.object.length_m;
      cmd.goal_m = c.torque_law == "original" ? torque_goal_original(o.position(), o.theta_rad, L, c.C * L)
                                              : torque_goal(m.pivot_m, o.theta_rad, c.C * L);
      cmd.mode = Mode::push;
      break;
    }

    case ControllerType::orientation: {
      const auto n = c.targets_rad.size();
      std::size_t idx = c.target_every_steps > 0 ? std::size_t(m.step / c.target_every_steps) % n : 0;
      if (idx != st.target_index) {
        st.target_index = idx;
        st.reached = false;
      }
      const double target = c.targets_rad[idx];
      cmd.target_theta_rad = target;
      if (std::abs(o.theta_rad - target) < c.reached_tol_rad && c.park_when_reached) st.reached = true;
      if (st.reached) {
        cmd.goal_m = target < kPi / 2 ? Vec2{c.park_x_m, c.park_y_m} : Vec2{c.park_alt_x_m, c.park_alt_y_m};
        cmd.mode = Mode::park;
      } else {
        cmd.goal_m = orient_goal(c, o, target);
        cmd.mode = Mode::orient;
      }
      break;
    }

    case ControllerType::translation:
      cmd.goal_m = translation_goal(o, c.goal_theta_rad, c.k_tau_m_per_rad, c.push_dir_rad, c.k_tau_clamp_m);
      cmd.target_theta_rad = c.goal_theta_rad;
      cmd.mode = Mode::translate;
      break;

    case ControllerType::line: {
      const Line l{c.line_a, c.line_b, c.line_c};
      // The original law approaches at a fixed angle first and switches, latched, once the COM
      // is within approach_tol_m of P (infinity norm); eq. (9) has a single phase.
      if (c.line_law == "original" && st.phase == 0 &&
          inf_dist(o.position(), nearest_point(l, o.position())) < c.approach_tol_m)
        st.phase = 1;
      if (c.line_law != "original") st.phase = 1;
      const double target = st.phase == 0 ? c.approach_theta_rad : perpendicular_angle(l, o.theta_rad);
      cmd.goal_m = line_goal(c, o, l, target);
      cmd.target_theta_rad = target;
      cmd.has_line = true;
      cmd.line = l;
      cmd.mode = st.phase == 0 ? Mode::approach : Mode::follow;
      break;
    }

    case ControllerType::pose: {
      // Alg. 2. The final line passes through the goal G with normal angle goal_theta (lines 1-3).
      // Phase 1 (lines 4-13): move the COM to the final line, at its nearest point P, with the long
      // axis perpendicular to the auxiliary line (along theta_t = goal_theta + pi/2), until
      // d = |P - O| < C. Phase 2 (line 14): follow the final line to G with the long axis
      // perpendicular to it. Both phases push perpendicular to the long axis, the purpose the
      // paper gives Alg. 2; each push is the law of eq. (7) with its direction toward the phase's
      // point (toward P, then along the line toward G), since eq. (9) as printed does not bring
      // the object to the line (see line.h). Eq. (7) holds the axis only near its target, and
      // Alg. 2 asks for a quarter turn at the start of each phase, so while the axis error exceeds
      // alg2_orient_enter_rad the object is first turned in place by eq. (6) (from the swarm's
      // side), until the error is below alg2_orient_exit_rad (a hysteresis, so the two laws do not
      // chatter).
      const double tg = c.pose_theta_rad;
      const Vec2 G{c.pose_x_m, c.pose_y_m}, O = o.position();
      const Line final_line{std::cos(tg), std::sin(tg), -std::cos(tg) * G.x - std::sin(tg) * G.y};
      const Vec2 P = nearest_point(final_line, O);
      if (st.phase == 0 && norm(P - O) < c.alg2_C_m) st.phase = 1;
      Line l = final_line;
      Vec2 toward = G;
      if (st.phase == 0) {
        const double tt = tg + kPi / 2;  // lines 7-10: the auxiliary line through P
        l = {std::cos(tt), std::sin(tt), -std::cos(tt) * P.x - std::sin(tt) * P.y};
        toward = P;
      }
      const double target = perpendicular_angle(l, o.theta_rad);
      const double err = std::abs(wrap_half_pi(o.theta_rad - target));
      if (!st.orienting && err > c.alg2_orient_enter_rad) st.orienting = true;
      if (st.orienting && err < c.alg2_orient_exit_rad) st.orienting = false;
      cmd.target_theta_rad = target;
      cmd.has_line = true;
      cmd.line = l;
      const Vec2 d = toward - O;
      const double push = norm(d) > 1e-9 ? std::atan2(d.y, d.x) : tg;
      cmd.push_dir = dir(push);
      if (st.orienting) {
        cmd.goal_m = orientation_goal_sided(o, target, m.swarm.mean_m, c.k_orient_m_per_rad, c.orient_clamp_m);
        cmd.mode = Mode::orient;
      } else {
        cmd.goal_m = translation_goal(o, target, c.k_tau_m_per_rad, push, c.k_tau_clamp_m);
        cmd.mode = st.phase == 0 ? Mode::approach : Mode::follow;
      }
      break;
    }

    case ControllerType::pose_naive: {
      // Alg. 1 in the goal frame (x along the goal's major axis). Each inner while-loop is a
      // mode; the transitions are evaluated until a loop condition holds (at most one cycle).
      const double tg = c.pose_theta_rad;
      const Vec2 ex = dir(tg), ey = perp(ex), rel = o.position() - Vec2{c.pose_x_m, c.pose_y_m};
      const double x = dot(rel, ex), y = dot(rel, ey), th = wrap_half_pi(o.theta_rad - tg);
      const bool ok_t = std::abs(th) <= c.T_theta_rad, ok_x = std::abs(x) <= c.T_x_m, ok_y = std::abs(y) <= c.T_y_m;
      if (!st.started) {
        st.mode = Mode::orient;
        st.started = true;
      }
      for (int k = 0; k < 4; ++k) {
        if (st.mode == Mode::orient && ok_t) st.mode = Mode::translate_x;
        else if (st.mode == Mode::translate_x && ok_x) st.mode = Mode::translate_y;
        else if (st.mode == Mode::translate_y && ok_y) st.mode = (ok_t && ok_x) ? Mode::done : Mode::orient;
        else if (st.mode == Mode::done && !(ok_t && ok_x && ok_y)) st.mode = Mode::orient;
        else break;
      }
      cmd.mode = st.mode;
      cmd.target_theta_rad = o.theta_rad - th;  // tg, the representative nearest the object's axis
      if (st.mode == Mode::orient) {
        cmd.goal_m = orientation_goal(o, cmd.target_theta_rad, c.k_orient_m_per_rad, c.orient_clamp_m);
      } else if (st.mode == Mode::translate_x || st.mode == Mode::translate_y) {
        const Vec2 axis = st.mode == Mode::translate_x ? ex : ey;
        const double e = st.mode == Mode::translate_x ? x : y;
        const Vec2 d = (e > 0 ? -1.0 : 1.0) * axis;  // push toward the goal
        cmd.goal_m =
            translation_goal(o, cmd.target_theta_rad, c.k_tau_m_per_rad, std::atan2(d.y, d.x), c.k_tau_clamp_m);
      } else {
        cmd.goal_m = m.swarm.mean_m;
        cmd.force_on = false;
      }
      break;
    }

    case ControllerType::pose_prev: {
      // The page that produced Fig. 8's data (reference §4.6): orientation control toward the
      // approach angle until the object passes half-way in x, then toward the goal angle.
      const double half_x = s.object.x_m + (c.pose_x_m - s.object.x_m) / 2;
      if (st.phase == 0 && o.x_m > half_x) st.phase = 1;
      const double target = st.phase == 0 ? c.approach_theta_rad : c.pose_theta_rad;
      cmd.goal_m = orientation_goal(o, target, c.k_orient_m_per_rad, c.orient_clamp_m);
      cmd.target_theta_rad = target;
      cmd.mode = Mode::orient;
      break;
    }
  }

  // Force off near the goal pose (stop_radius_m, infinity norm: the original's per-axis box).
  const bool has_pose =
      c.type == ControllerType::pose || c.type == ControllerType::pose_prev || c.type == ControllerType::pose_naive;
  // Alg. 2 also holds the goal angle: it is done only with the axis within T_theta of it; once
  // done it stays done until the pose is off by twice the tolerances (the robots settling after
  // the force goes off nudge the object, and must not restart the task).
  const double slack = c.type == ControllerType::pose && st.mode == Mode::done ? 2.0 : 1.0;
  const bool angle_ok =
      c.type != ControllerType::pose || std::abs(wrap_half_pi(o.theta_rad - c.pose_theta_rad)) <= slack * c.T_theta_rad;
  if (has_pose && c.stop_radius_m > 0 && angle_ok &&
      inf_dist(o.position(), {c.pose_x_m, c.pose_y_m}) < slack * c.stop_radius_m) {
    cmd.mode = Mode::done;
    cmd.force_on = false;
    cmd.goal_m = m.swarm.mean_m;
  }
  return cmd;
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

  // Variance control, except while parked or done (reference §3.7: tested only while not reached).
  const auto& h = c.hysteresis;
  if (h.enabled && cmd.mode != Mode::park && cmd.mode != Mode::done) {
    const bool reached_goal = h.reach_trigger_m > 0 && inf_dist(m.swarm.mean_m, cmd.goal_m) < h.reach_trigger_m;
    st.regather =
        next_regather(st.regather, m.swarm.var_x_m2, m.swarm.var_y_m2, h.var_max_m2, h.var_min_m2, reached_goal);
    if (st.regather && h.corner_rule == CornerRule::behind && norm(cmd.push_dir) > 0) {
      const double W = s.workspace.width_m, H = s.workspace.height_m;
      const Vec2 O = m.object.position();
      Vec2 best{0.0, 0.0};
      for (Vec2 k : {Vec2{0.0, 0.0}, Vec2{W, 0.0}, Vec2{0.0, H}, Vec2{W, H}})
        if (dot(k - O, cmd.push_dir) < dot(best - O, cmd.push_dir)) best = k;
      cmd.goal_m = best;
      cmd.mode = Mode::regather;
    } else if (st.regather) {
      const bool alt = h.corner_rule == CornerRule::by_target && std::isfinite(cmd.target_theta_rad) &&
                       cmd.target_theta_rad >= kPi / 2;
      cmd.goal_m = alt ? Vec2{h.corner_alt_x_m, h.corner_alt_y_m} : Vec2{h.corner_x_m, h.corner_y_m};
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
