// SPDX-License-Identifier: MIT
#include "core/outcome.h"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace gs {

double object_wall_clearance_m(const Scenario& s, Pose o) {
  const double a = s.object.length_m / 2, b = s.object.width_m / 2;
  const Vec2 e = dir(o.theta_rad), n = perp(e), O = o.position();
  const double lo = s.workspace.wall_inset_m, hx = s.workspace.width_m - lo, hy = s.workspace.height_m - lo;
  double c = 1e300;
  for (double i : {-1.0, 1.0})
    for (double j : {-1.0, 1.0}) {
      const Vec2 p = O + (i * a) * e + (j * b) * n;
      c = std::min({c, p.x - lo, hx - p.x, p.y - lo, hy - p.y});
    }
  return c;
}

OutcomeTracker::OutcomeTracker(const Scenario& s, OutcomeTolerances tol) : sc_(s), tol_(tol) {}

void OutcomeTracker::observe(const TrajectoryRow& r) {
  if (!any_) {
    first_ = r;
    any_ = true;
  }
  const double dt = sc_.physics.dt_s;
  if (r.step > 0) mode_s_[to_string(r.mode)] += dt;
  last_ = r;
  const auto type = sc_.controller.type;
  const double t = r.t_s;
  if (type == ControllerType::torque) {
    max_rotation_deg_ = std::max(max_rotation_deg_, deg(first_.object.theta_rad - r.object.theta_rad));
  } else if (type == ControllerType::orientation) {
    if (targets_.empty() || targets_.back()["target_rad"].get<double>() != r.target_theta_rad)
      targets_.push_back({{"target_rad", r.target_theta_rad},
                          {"target_deg", deg(r.target_theta_rad)},
                          {"start_s", t},
                          {"reached_s", nullptr}});
    auto& g = targets_.back();
    const double err = std::abs(r.object.theta_rad - r.target_theta_rad);
    if (g["reached_s"].is_null() && err < tol_.orientation_rad) g["reached_s"] = t;
    g["final_error_deg"] = deg(err);
  } else if (type == ControllerType::translation) {
    if (r.object.x_m - first_.object.x_m >= 10.0)
      max_abs_dtheta_after_advance_ =
          std::max(max_abs_dtheta_after_advance_,
                   std::abs(wrap_half_pi(r.object.theta_rad - sc_.controller.translation.goal_theta_rad)));
  }
  if (type == ControllerType::line && r.has_line) {
    const auto& c = sc_.controller.line;
    const Line l{c.a, c.b, c.c};
    const double d = norm(nearest_point(l, r.object.position()) - r.object.position());
    const double a = std::abs(wrap_half_pi(r.object.theta_rad - std::atan2(l.b, l.a)));
    if (first_reached_line_s_ < 0 && d < tol_.line_distance_m && a < tol_.line_angle_rad) first_reached_line_s_ = t;
  }
  if (const auto goal = goal_pose(sc_.controller)) {
    const double d = norm(r.object.position() - goal->position());
    const double a = std::abs(wrap_half_pi(r.object.theta_rad - goal->theta_rad));
    if (first_reached_pose_s_ < 0 && d < tol_.pose_position_m && a < tol_.pose_angle_rad) first_reached_pose_s_ = t;
    const bool inside = std::abs(r.object.x_m - goal->x_m) <= tol_.hold_axis_m &&
                        std::abs(r.object.y_m - goal->y_m) <= tol_.hold_axis_m && a <= tol_.hold_angle_rad;
    if (!inside) inside_since_s_ = -1.0;
    else if (inside_since_s_ < 0) inside_since_s_ = t;
    if (held_s_ < 0 && inside && t - inside_since_s_ >= tol_.hold_s - 1e-9) held_s_ = inside_since_s_;
    const auto& h = sc_.controller.hysteresis;
    const bool spread = std::max(r.swarm.var_x_m2, r.swarm.var_y_m2) > h.var_max_m2;
    split_window_.push_back(spread);
    split_count_ += spread;
    if (double(split_window_.size()) * dt > tol_.split_window_s) {
      split_count_ -= split_window_.front();
      split_window_.pop_front();
    }
  }
}

nlohmann::json OutcomeTracker::finish() const {
  nlohmann::json o;
  const auto& c = sc_.controller;
  o["task"] = to_string(c.type);
  nlohmann::json modes = nlohmann::json::object();
  for (auto& [m, s] : mode_s_) modes[m] = s;
  o["time_in_mode_s"] = modes;
  switch (c.type) {
    case ControllerType::torque:
      o["rotation_deg"] = deg(first_.object.theta_rad - last_.object.theta_rad);
      o["max_rotation_deg"] = max_rotation_deg_;
      o["C_fraction_of_L"] = c.torque.C;
      break;
    case ControllerType::orientation:
      o["targets"] = targets_;
      break;
    case ControllerType::translation:
      o["advance_m"] = last_.object.x_m - first_.object.x_m;
      o["final_abs_dtheta_deg"] = deg(std::abs(wrap_half_pi(last_.object.theta_rad - c.translation.goal_theta_rad)));
      o["max_abs_dtheta_after_10m_deg"] = deg(max_abs_dtheta_after_advance_);
      break;
    case ControllerType::line: {
      const Line l{c.line.a, c.line.b, c.line.c};
      const Vec2 O = last_.object.position();
      o["final_distance_to_line_m"] = norm(nearest_point(l, O) - O);
      o["final_angle_error_deg"] = deg(std::abs(wrap_half_pi(last_.object.theta_rad - std::atan2(l.b, l.a))));
      o["reached"] = first_reached_line_s_ >= 0;
      o["reached_s"] = first_reached_line_s_ >= 0 ? nlohmann::json(first_reached_line_s_) : nlohmann::json();
      o["tolerance_m"] = tol_.line_distance_m;
      o["tolerance_deg"] = deg(tol_.line_angle_rad);
      break;
    }
    default:
      break;
  }
  if (const auto goal = goal_pose(c)) {
    o["final_position_error_m"] = norm(last_.object.position() - goal->position());
    o["final_angle_error_deg"] = deg(std::abs(wrap_half_pi(last_.object.theta_rad - goal->theta_rad)));
    o["reached"] = first_reached_pose_s_ >= 0;
    o["reached_s"] = first_reached_pose_s_ >= 0 ? nlohmann::json(first_reached_pose_s_) : nlohmann::json();
    o["tolerance_m"] = tol_.pose_position_m;
    o["tolerance_deg"] = deg(tol_.pose_angle_rad);
    o["final_dx_m"] = last_.object.x_m - goal->x_m;
    o["final_dy_m"] = last_.object.y_m - goal->y_m;
    o["held"] = held_s_ >= 0;
    o["time_to_goal_s"] = held_s_ >= 0 ? nlohmann::json(held_s_) : nlohmann::json();
    o["hold_rule"] = {{"axis_m", tol_.hold_axis_m}, {"angle_deg", deg(tol_.hold_angle_rad)}, {"hold_s", tol_.hold_s}};
    const double wall = object_wall_clearance_m(sc_, last_.object);
    o["final_wall_clearance_m"] = wall;
    const double split = split_window_.empty() ? 0.0 : double(split_count_) / double(split_window_.size());
    o["split_fraction_last_60s"] = split;
    const char* failure = held_s_ >= 0                   ? nullptr
                          : wall < tol_.wall_clearance_m ? "wall"
                          : split > tol_.split_fraction  ? "split"
                                                         : "timeout";
    o["failure"] = failure ? nlohmann::json(failure) : nlohmann::json();
    // The same as numbers, which a sweep's outputs can keep.
    for (const char* f : {"wall", "split", "timeout"})
      o[std::string("failure_") + f] = failure != nullptr && std::string_view(failure) == f;
  }
  return o;
}

}  // namespace gs
