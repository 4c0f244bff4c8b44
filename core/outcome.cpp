// SPDX-License-Identifier: MIT
#include "core/outcome.h"

#include <cmath>

namespace gs {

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
  }
  return o;
}

}  // namespace gs
