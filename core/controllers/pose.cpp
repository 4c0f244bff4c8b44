// SPDX-License-Identifier: MIT
#include "core/controllers/pose.h"

#include <algorithm>
#include <array>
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

Vec2 alg2_regather_corner(double W, double H, Vec2 O, Vec2 push_dir, double clear_m) {
  const std::array<Vec2, 4> corners{Vec2{0.0, 0.0}, Vec2{W, 0.0}, Vec2{0.0, H}, Vec2{W, H}};
  auto usable = [&](Vec2 k) { return norm(k - O) >= clear_m; };
  const bool any = std::any_of(corners.begin(), corners.end(), usable);
  const Vec2* best = nullptr;
  for (const Vec2& k : corners)
    if ((!any || usable(k)) && (!best || dot(k - O, push_dir) < dot(*best - O, push_dir))) best = &k;
  return *best;
}

Vec2 alg2_safe_point(const PoseDef& c, const PoseWorkspace& w, Vec2 P) {
  // The final line as G + t l; the slabs [margin, W - margin] and [margin, H - margin] bound t.
  const Vec2 G{c.x_m, c.y_m}, l = perp(dir(c.theta_rad));
  double lo = -1e300, hi = 1e300;
  auto slab = [&](double g, double d, double size) {
    if (std::abs(d) < 1e-12) return;
    double t0 = (c.wall_margin_m - g) / d, t1 = (size - c.wall_margin_m - g) / d;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  };
  slab(G.x, l.x, w.width_m);
  slab(G.y, l.y, w.height_m);
  lo = std::min(lo, 0.0);  // G always belongs to it
  hi = std::max(hi, 0.0);
  return G + std::clamp(dot(P - G, l), lo, hi) * l;
}

double alg2_cap_m(const PoseDef& c, double distance_left_m) {
  return std::clamp(c.cap_gain * distance_left_m, c.cap_min_m, std::max(c.cap_min_m, c.cap_max_m));
}

Vec2 alg2_hold_point(const PoseDef& c, const PoseWorkspace& w, Vec2 O, Vec2 M) {
  const Vec2 away = M - O;
  const double n = norm(away);
  const Vec2 u = n > 1e-9 ? (1.0 / n) * away : Vec2{1.0, 0.0};
  const Vec2 p = M + c.hold_retreat_m * u;
  return {std::clamp(p.x, 1.0, w.width_m - 1.0), std::clamp(p.y, 1.0, w.height_m - 1.0)};
}

namespace {

// The goal moved toward `mean` so that it is at most r from it.
Vec2 cap_toward(Vec2 goal, Vec2 mean, double r) {
  const Vec2 d = goal - mean;
  const double n = norm(d);
  return n > r ? mean + (r / n) * d : goal;
}

// The force-off command of alg2_done.
Command done_command(const Measurement& m) {
  Command cmd;
  cmd.mode = Mode::done;
  cmd.force_on = false;
  cmd.goal_m = m.swarm.mean_m;
  return cmd;
}

}  // namespace

Command alg2_printed(const PoseDef& c, const Measurement& m, ControllerState& st) {
  const Pose o = m.object;
  const Vec2 G{c.x_m, c.y_m}, O = o.position();
  const Line final_line = alg2_final_line(c);              // lines 1-3
  const Vec2 P = nearest_point(final_line, O);             // lines 5-6
  if (st.phase == 0 && norm(P - O) < c.C_m) st.phase = 1;  // lines 12-13
  // Line 11 on the auxiliary line toward P, or line 14 on the final line toward G.
  const Line l = st.phase == 0 ? alg2_auxiliary_line(c, P) : final_line;  // lines 7-10
  const Vec2 d = (st.phase == 0 ? P : G) - O;
  const double target = perpendicular_angle(l, o.theta_rad);
  Command cmd;
  if (alg2_done(c, o, st.mode == Mode::done)) cmd = done_command(m);
  else {
    const double push = norm(d) > 1e-9 ? std::atan2(d.y, d.x) : c.theta_rad;
    cmd.goal_m = translation_goal(o, target, c.k_tau_m_per_rad, push, c.k_tau_clamp_m);
    cmd.mode = st.phase == 0 ? Mode::approach : Mode::follow;
  }
  cmd.target_theta_rad = target;
  cmd.has_line = true;
  cmd.line = l;
  return cmd;
}

Command alg2_pose(const PoseDef& c, const PoseWorkspace& w, const Measurement& m, ControllerState& st) {
  const Pose o = m.object;
  const Vec2 G{c.x_m, c.y_m}, O = o.position(), M = m.swarm.mean_m;
  const Line final_line = alg2_final_line(c);                             // lines 1-3
  Vec2 P = nearest_point(final_line, O);                                  // lines 5-6
  if (c.safe_line) P = alg2_safe_point(c, w, P);                          // safe line
  if (st.phase == 0 && norm(P - O) < c.C_m) st.phase = 1;                 // lines 12-13
  const Line l = st.phase == 0 ? alg2_auxiliary_line(c, P) : final_line;  // lines 7-10
  const Vec2 toward = st.phase == 0 ? P : G;
  const double target = perpendicular_angle(l, o.theta_rad);
  const double err = std::abs(wrap_half_pi(o.theta_rad - target));
  if (!c.quarter_turn) st.orienting = false;
  else if (!st.orienting && err > c.orient_enter_rad) st.orienting = true;
  else if (st.orienting && err < c.orient_exit_rad) st.orienting = false;
  Command cmd;
  cmd.target_theta_rad = target;
  cmd.has_line = true;
  cmd.line = l;
  const Vec2 d = toward - O;
  const double push = norm(d) > 1e-9 ? std::atan2(d.y, d.x) : c.theta_rad;
  cmd.push_dir = dir(push);

  // Done once alg2_done holds, with its doubled tolerances while done (st.mode, as control()
  // records it); with hold, the swarm meanwhile gathers at the point chosen when it was reached.
  if (alg2_done(c, o, st.mode == Mode::done)) {
    if (st.done_step < 0) {
      st.done_step = m.step;
      st.hold_point_m = alg2_hold_point(c, w, O, M);
    }
    cmd.mode = Mode::done;
    cmd.force_on = c.hold;
    cmd.goal_m = c.hold ? st.hold_point_m : M;
    cmd.push_dir = {};
    st.retreating = false;
    return cmd;
  }
  st.done_step = -1;

  // Stall retreat: progress is the distance left to the phase's point plus the axis error as an
  // arc at the object's ends, measured afresh at each phase and turn, and not while regathering.
  const double progress = norm(d) + w.half_length_m * err;
  const int key = st.phase * 2 + int(st.orienting);
  if (key != st.progress_key || st.regather || st.retreating || progress < st.best_progress - 0.25) {
    st.progress_key = key;
    st.best_progress = progress;
    st.progress_step = m.step;
  }
  const double clear = c.clear_corner ? c.corner_clear_m : 0.0;
  if (c.stall_retreat && !st.retreating && double(m.step - st.progress_step) * w.dt_s > c.stall_s) st.retreating = true;
  if (st.retreating && norm(M - O) > c.stall_clear_m) st.retreating = false;
  if (st.retreating) {
    cmd.goal_m = alg2_regather_corner(w.width_m, w.height_m, O, cmd.push_dir, clear);
    cmd.mode = Mode::regather;
    return cmd;
  }

  if (st.orienting) {
    cmd.goal_m = orientation_goal_sided(o, target, M, c.k_orient_m_per_rad, c.orient_clamp_m);
    cmd.mode = Mode::orient;
  } else {
    cmd.goal_m = translation_goal(o, target, c.k_tau_m_per_rad, push, c.k_tau_clamp_m);
    cmd.mode = st.phase == 0 ? Mode::approach : Mode::follow;
  }
  if (c.force_cap) cmd.goal_m = cap_toward(cmd.goal_m, M, alg2_cap_m(c, norm(G - O)));
  return cmd;
}

}  // namespace gs
