// SPDX-License-Identifier: MIT
#include "core/controllers/pose_steered.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gs {
namespace {

Vec2 unit_or(Vec2 v, Vec2 fallback) {
  const double n = norm(v);
  return n > 1e-12 ? (1.0 / n) * v : fallback;
}

// The goal moved toward `mean` so that it is at most r from it (the force cap).
Vec2 cap_toward(Vec2 goal, Vec2 mean, double r) {
  const Vec2 d = goal - mean;
  const double n = norm(d);
  return n > r ? mean + (r / n) * d : goal;
}

Vec2 inside(const PoseWorkspace& w, Vec2 p, double margin_m) {
  return {std::clamp(p.x, margin_m, w.width_m - margin_m), std::clamp(p.y, margin_m, w.height_m - margin_m)};
}

// A rectangle in the object's frame: centre O, axes e (long) and n, half sizes A x B.
struct Rect {
  Vec2 O, e, n;
  double A, B;
  Vec2 local(Vec2 p) const { return {dot(p - O, e), dot(p - O, n)}; }
  Vec2 world(Vec2 q) const { return O + q.x * e + q.y * n; }
  bool contains(Vec2 p) const {
    const Vec2 q = local(p);
    return std::abs(q.x) < A && std::abs(q.y) < B;
  }
  // Whether the segment p0-p1 passes through the open rectangle (Liang-Barsky clipping).
  bool blocks(Vec2 p0, Vec2 p1) const {
    const Vec2 a = local(p0), d = local(p1) - a;
    double t0 = 0.0, t1 = 1.0;
    const std::array<std::pair<double, double>, 4> planes{
        {{-d.x, a.x + A}, {d.x, A - a.x}, {-d.y, a.y + B}, {d.y, B - a.y}}};
    for (auto [p, q] : planes) {
      if (std::abs(p) < 1e-12) {
        if (q <= 0) return false;
        continue;
      }
      const double r = q / p;
      if (p < 0) t0 = std::max(t0, r);
      else t1 = std::min(t1, r);
      if (t0 >= t1) return false;
    }
    return t1 - t0 > 1e-6;
  }
};

}  // namespace

SteerLine pose_steered_final_line(const PoseDef& c, const PoseWorkspace& w, double b, double line_sign) {
  SteerLine l;
  l.G = {c.x_m, c.y_m};
  l.u = line_sign * perp(dir(c.theta_rad));
  // The object at P in the goal's orientation, and the swarm behind it (a disc of 2.5 m radius
  // standoff_m behind the face), stay wall_margin_m inside the walls: bound t for each of their
  // extreme points G + q - t u.
  const Vec2 e = dir(c.theta_rad);
  const double a = w.half_length_m, m = c.steer.wall_margin_m, back = b + c.steer.standoff_m + 2.5;
  const std::array<Vec2, 8> extremes{a * e + b * l.u,
                                     a * e - b * l.u,
                                     -a * e + b * l.u,
                                     -a * e - b * l.u,
                                     -back * l.u + Vec2{2.5, 0},
                                     -back * l.u - Vec2{2.5, 0},
                                     -back * l.u + Vec2{0, 2.5},
                                     -back * l.u - Vec2{0, 2.5}};
  double t = 1e300;
  auto bound = [&](double g, double u, double size) {  // g - t u in [m, size - m]
    if (u > 1e-12) t = std::min(t, (g - m) / u);
    else if (u < -1e-12) t = std::min(t, (size - m - g) / -u);
  };
  for (const Vec2& q : extremes) {
    bound(l.G.x + q.x, l.u.x, w.width_m);
    bound(l.G.y + q.y, l.u.y, w.height_m);
  }
  l.t_max = std::max(t, 0.0);
  return l;
}

Vec2 pose_steered_P(const SteerDef& s, const SteerLine& l, Vec2 O) {
  const double along = dot(l.G - O, l.u);  // distance left along the line
  return l.G - std::min(std::max(along, s.runup_m), l.t_max) * l.u;
}

double pose_steered_choose_sign(const PoseDef& c, const PoseWorkspace& w, double b, Vec2 O) {
  double best_sign = 1.0, best_cost = 1e300;
  for (double sign : {1.0, -1.0}) {
    const SteerLine l = pose_steered_final_line(c, w, b, sign);
    const Vec2 P = pose_steered_P(c.steer, l, O);
    const double short_runup = std::max(0.0, c.steer.runup_m - l.t_max);
    const double cost = norm(P - O) + norm(l.G - P) + 5.0 * short_runup;
    if (cost < best_cost) {
      best_cost = cost;
      best_sign = sign;
    }
  }
  return best_sign;
}

Vec2 pose_steered_carrot(const SteerDef& s, const SteerLine& l, Vec2 O, Vec2 P, int phase) {
  if (phase == 0) {
    const double dP = norm(P - O);
    return P + std::max(0.0, s.lookahead_m - dP) * l.u;
  }
  const double along = dot(l.G - O, l.u);
  return l.G - (along - s.lookahead_m) * l.u;
}

double pose_steered_offset_m(const SteerDef& s, double e) {
  return std::clamp(-s.k_steer_m_per_rad * e, -s.steer_clamp_m, s.steer_clamp_m);
}

Vec2 pose_steered_route(Pose object, double a, double b, double clearance, const PoseWorkspace& w, Vec2 from, Vec2 to) {
  const Vec2 e = dir(object.theta_rad);
  const Rect block{object.position(), e, perp(e), a + 0.5 * clearance, b + 0.5 * clearance};
  const Rect object_rect{object.position(), e, perp(e), a, b};
  if (block.contains(from) && !object_rect.blocks(from, to)) return to;
  if (block.contains(from)) {  // pressed on a face: leave it straight out
    Vec2 q = block.local(from);
    if (block.A - std::abs(q.x) < block.B - std::abs(q.y)) q.x = (q.x >= 0 ? 1 : -1) * (a + clearance);
    else q.y = (q.y >= 0 ? 1 : -1) * (b + clearance);
    return block.world(q);
  }
  if (!block.blocks(from, to)) return to;
  // Dijkstra over from, to and the four corners of the rectangle enlarged by the clearance.
  constexpr int kN = 6;
  std::array<Vec2, kN> node{from, to};
  const Rect corners{object.position(), e, perp(e), a + clearance, b + clearance};
  node[2] = corners.world({corners.A, corners.B});
  node[3] = corners.world({-corners.A, corners.B});
  node[4] = corners.world({-corners.A, -corners.B});
  node[5] = corners.world({corners.A, -corners.B});
  auto usable = [&](int i) {
    const Vec2 p = node[i];
    return i < 2 || (p.x > 0.5 && p.x < w.width_m - 0.5 && p.y > 0.5 && p.y < w.height_m - 0.5);
  };
  std::array<double, kN> dist;
  std::array<int, kN> prev;
  std::array<bool, kN> done{};
  dist.fill(1e300);
  prev.fill(-1);
  dist[0] = 0.0;
  for (int it = 0; it < kN; ++it) {
    int u = -1;
    for (int i = 0; i < kN; ++i)
      if (!done[i] && dist[i] < 1e300 && (u < 0 || dist[i] < dist[u])) u = i;
    if (u < 0) break;
    done[u] = true;
    for (int v = 0; v < kN; ++v) {
      if (done[v] || !usable(v) || block.blocks(node[u], node[v])) continue;
      if (dist[u] + norm(node[v] - node[u]) < dist[v]) {
        dist[v] = dist[u] + norm(node[v] - node[u]);
        prev[v] = u;
      }
    }
  }
  if (prev[1] < 0) return to;  // no way round inside the workspace: straight on
  // The first node of the path more than 1 m from `from` (a corner the swarm is at is passed).
  std::array<int, kN> path{};
  int n = 0;
  for (int v = 1; v != 0; v = prev[v]) path[n++] = v;
  for (int k = n - 1; k >= 0; --k)
    if (norm(node[path[k]] - from) > 1.0) return node[path[k]];
  return to;
}

namespace {

// Whether the object is within the tolerances (per world axis, and its axis).
bool within(Pose o, Vec2 G, double goal_theta, double tol_m, double tol_rad) {
  return inf_distance(o.position(), G) < tol_m && std::abs(wrap_half_pi(o.theta_rad - goal_theta)) < tol_rad;
}

// Restart the approach: a fresh direction of travel, phase 0, no face.
void restart(const PoseDef& c, const PoseWorkspace& w, double b, Vec2 O, ControllerState& st, double sign) {
  st.line_sign = sign != 0.0 ? sign : pose_steered_choose_sign(c, w, b, O);
  st.phase = 0;
  st.face = 0;
  st.engaged = false;
  st.corner = -1;
}

}  // namespace

int pose_steered_corner(const PoseWorkspace& w, Pose object, double a, double b, Vec2 from, Vec2 then) {
  const std::array<Vec2, 4> corners{Vec2{0.0, 0.0}, Vec2{w.width_m, 0.0}, Vec2{0.0, w.height_m},
                                    Vec2{w.width_m, w.height_m}};
  const Vec2 e = dir(object.theta_rad);
  const Rect rect{object.position(), e, perp(e), a + 1.0, b + 1.0};
  int best = 0;
  double best_cost = 1e300;
  for (int k = 0; k < 4; ++k) {
    const Vec2 K = corners[std::size_t(k)];
    double cost = norm(K - from) + norm(then - K);
    if (rect.blocks(from, K)) cost += 40.0;
    if (norm(K - object.position()) < a + 8.0) cost += 1000.0;
    if (cost < best_cost) {
      best_cost = cost;
      best = k;
    }
  }
  return best;
}

Command alg2_steered(const PoseDef& c, const PoseWorkspace& w, double b, const Measurement& m, ControllerState& st,
                     const HysteresisDef& hy) {
  const SteerDef& s = c.steer;
  const Pose o = m.object;
  const Vec2 O = o.position(), M = m.swarm.mean_m, G{c.x_m, c.y_m};
  const double a = w.half_length_m;
  if (st.line_sign == 0.0) restart(c, w, b, O, st, 0.0);
  Command cmd;
  cmd.target_theta_rad = c.theta_rad;

  // Hold (done): the swarm backs away from the face it pushed and waits, until the object leaves
  // the wider resume tolerances; then the approach starts afresh.
  const bool was_done = st.mode == Mode::done;
  if (was_done ? within(o, G, c.theta_rad, s.resume_m, s.resume_rad)
               : within(o, G, c.theta_rad, s.done_m, s.done_rad)) {
    if (!was_done) {
      const Vec2 d = st.face != 0 ? double(st.face) * perp(dir(o.theta_rad)) : unit_or(O - M, {1.0, 0.0});
      st.hold_point_m = inside(w, M - s.hold_retreat_m * d, 1.0);
      st.done_step = m.step;
    }
    cmd.mode = Mode::done;
    cmd.goal_m = cap_toward(st.hold_point_m, M, s.travel_cap_m);
    return cmd;
  }
  if (was_done) restart(c, w, b, O, st, 0.0);
  st.done_step = -1;

  SteerLine line = pose_steered_final_line(c, w, b, st.line_sign);  // lines 1-3
  const double along = dot(line.G - O, line.u);                     // distance left to G
  const double lateral = dot(O - line.G, perp(line.u));
  // Phase 1 missed G (passed it, or stopped on it off the line or at the wrong angle): approach
  // again from the far side.
  if (st.phase == 1 && (along < -c.steer.resume_m || (along < 0.2 && std::abs(lateral) > s.resume_m) ||
                        std::abs(lateral) > 2.0 * s.switch_m)) {
    restart(c, w, b, O, st, std::abs(lateral) > 2.0 * s.switch_m ? 0.0 : -st.line_sign);
    line = pose_steered_final_line(c, w, b, st.line_sign);
  }
  const Vec2 P = pose_steered_P(s, line, O);                    // lines 5-6, with the run-up
  if (st.phase == 0 && norm(P - O) < s.switch_m) st.phase = 1;  // lines 12-13
  const Vec2 carrot = pose_steered_carrot(s, line, O, P, st.phase);
  cmd.has_line = true;
  cmd.line = st.phase == 0 ? alg2_auxiliary_line(c, P) : alg2_final_line(c);  // lines 7-10 / 14

  // The face to push: its normal toward the carrot; changed only when the carrot is well behind.
  const Vec2 h = unit_or(carrot - O, line.u), n_obj = perp(dir(o.theta_rad));
  const double toward = dot(n_obj, h);
  if (st.face == 0) {
    st.face = std::abs(toward) > 0.3 ? (toward > 0 ? 1 : -1) : (dot(O - M, n_obj) > 0 ? 1 : -1);
    st.engaged = false;
  } else if (double(st.face) * toward < -0.3) {
    st.face = -st.face;
    st.engaged = false;
  }
  const Vec2 d = double(st.face) * n_obj, t = perp(d);
  cmd.push_dir = d;
  const double e = std::atan2(cross(d, h), dot(d, h));  // heading error, CCW positive
  // Trim: on G, the axis is turned onto goal_theta by a push at the face's end, which moves the
  // centre on by only I/(m s) per rad (13.3 m^2 / 4 m = 3.3 m/rad, 0.3 m for 5 deg).
  const double axis_error = wrap_half_pi(c.theta_rad - o.theta_rad);
  const bool trim = st.phase == 1 && along < s.trim_m;
  const double offset = trim ? (axis_error > 0 ? -1.0 : 1.0) * s.steer_clamp_m : pose_steered_offset_m(s, e);

  // Is the swarm on the face? Engaged once behind it and within its ends; lost when its mean is
  // past the object's middle or beyond an end.
  const double behind = dot(M - O, d), across = dot(M - O, t);
  // (A swarm pressed flat on the face has its mean only a robot's width behind it.)
  if (st.engaged) st.engaged = behind < -0.5 * b && std::abs(across) < a + 0.5;
  else st.engaged = behind < -(b + 0.3) && std::abs(across) < a - 0.5 && std::abs(across - offset) < 2.5;
  const Vec2 stage = inside(w, O - (b + s.standoff_m) * d + offset * t, 0.8);
  // Variance control (the paper's hysteresis, §IV), with the spread measured along and across the
  // face while the swarm is at it: a swarm pushing a face flattens along it, which is harmless up to
  // about a uniform spread over the whole face ((2a)^2 / 12), while a spread across it shows robots
  // on the far side. Elsewhere both world axes against var_max_m2, as the paper. A spread swarm
  // regathers in a corner away from the object, chosen once.
  const double var = std::max(m.swarm.var_x_m2, m.swarm.var_y_m2);
  const bool at_face = st.engaged || norm(M - stage) < 3.0;
  auto var_on = [&](Vec2 v) {
    return v.x * v.x * m.swarm.var_x_m2 + 2 * v.x * v.y * m.swarm.cov_xy_m2 + v.y * v.y * m.swarm.var_y_m2;
  };
  const bool spread =
      at_face ? var_on(t) > s.spread_along_factor * a * a / 3.0 || var_on(d) > s.spread_across_factor * hy.var_max_m2
              : var > hy.var_max_m2;
  if (st.corner < 0 && hy.enabled && spread) {
    st.corner = pose_steered_corner(w, o, a, b, M, stage);
    st.corner_step = -1;
  }
  // Stall: a swarm jammed between the object and the walls, or wrapped round an end with its
  // mean on its goal, moves neither itself nor the object; it regathers too.
  const bool moved = norm(M - st.stall_mean_m) > 1.0 || norm(O - st.stall_object.position()) > 0.3 ||
                     std::abs(o.theta_rad - st.stall_object.theta_rad) > 0.05;
  if (moved || st.corner >= 0) {
    st.progress_step = m.step;
    st.stall_mean_m = M;
    st.stall_object = o;
  }
  if (st.corner < 0 && s.stall_s > 0 && double(m.step - st.progress_step) * w.dt_s > s.stall_s) {
    st.corner = pose_steered_corner(w, o, a, b, M, stage);
    st.corner_step = -1;
  }
  if (st.corner >= 0) {
    // Left once compact (var_min_m2), or corner_wait_s after reaching the corner: a few robots
    // left on the object keep the variance up however long the rest waits.
    const Vec2 K{st.corner % 2 ? w.width_m : 0.0, st.corner / 2 ? w.height_m : 0.0};
    if (st.corner_step < 0 && norm(M - K) < 6.0) st.corner_step = m.step;
    if (var < hy.var_min_m2 || (st.corner_step >= 0 && double(m.step - st.corner_step) * w.dt_s > s.corner_wait_s))
      st.corner = -1;
  }
  if (st.corner >= 0) {
    const Vec2 K{st.corner % 2 ? w.width_m : 0.0, st.corner / 2 ? w.height_m : 0.0};
    cmd.goal_m = cap_toward(pose_steered_route(o, a, b, s.clearance_m, w, M, K), M, s.travel_cap_m);
    cmd.mode = Mode::regather;
    st.engaged = false;
    return cmd;
  }
  if (!st.engaged) {
    cmd.goal_m = cap_toward(pose_steered_route(o, a, b, s.clearance_m, w, M, stage), M, s.travel_cap_m);
    cmd.mode = Mode::reposition;
    return cmd;
  }
  // The push: eq. (7)'s goal inside the object, offset by the steering, capped.
  double cap = s.push_cap_m;
  if (st.phase == 1) cap = std::clamp(s.slow_gain * along, s.slow_min_m, s.push_cap_m);
  if (trim) cap = std::clamp(s.trim_gain_m_per_rad * std::abs(axis_error), 0.5 * s.slow_min_m, s.slow_min_m);
  cmd.goal_m = cap_toward(O + offset * t, M, cap);
  cmd.mode = trim ? Mode::orient : st.phase == 0 ? Mode::approach : Mode::follow;
  return cmd;
}

}  // namespace gs
