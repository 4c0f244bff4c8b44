// SPDX-License-Identifier: MIT
// Orientation control of a free object, eq. (6) of the paper (§IV.b):
//   goal = O + K_orient (O_theta - goal_theta) (cos O_theta, sin O_theta)
// The goal lies on the object's major axis, on the side that pushing from -x turns toward the
// target. clamp_m > 0 limits |K_orient (O_theta - goal_theta)|, as the original's cited file did
// (+/-4 m, keeping the goal inside the object so the swarm keeps pressing).
//
// orientation_goal_sided() is eq. (6) for a swarm that may come from any side: the offset's sign
// is taken from the side of the major axis the swarm mean is on, so that its push (across the
// axis, toward the goal on the axis) turns the object toward the target. With the swarm at -x of
// an object whose axis points into the upper half-plane it is eq. (6) exactly. Alg. 2 needs it,
// because there the swarm meets the object from wherever the last push left it.
//
// orientation_goal_fixed_point() is the bang-bang law that produced the data of Fig. 3
// (the original torqueCont3 page): goal = O + s (-a cos O_theta, -b sin O_theta), s = sign(goal_theta - pi/2),
// a = 6 m, b = 4 m; it uses no gain and no angle error.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry.h"

namespace gs {

/// Eq. (6). k_m_per_rad = K_orient (original 10 m/rad); clamp_m = 0 for none.
inline Vec2 orientation_goal(Pose object, double goal_theta_rad, double k_m_per_rad, double clamp_m) {
  double offset = k_m_per_rad * (object.theta_rad - goal_theta_rad);
  if (clamp_m > 0) offset = std::clamp(offset, -clamp_m, clamp_m);
  return object.position() + offset * dir(object.theta_rad);
}

/// Eq. (6) with the sign from the swarm's side (see the file comment). swarm_mean_m: the swarm's
/// mean position, m. Typical values as eq. (6): K = 10 m/rad, clamp 4 m (inside the half-length).
inline Vec2 orientation_goal_sided(Pose object, double goal_theta_rad, Vec2 swarm_mean_m, double k_m_per_rad,
                                   double clamp_m) {
  const Vec2 e = dir(object.theta_rad);
  const double side = dot(swarm_mean_m - object.position(), perp(e)) >= 0 ? 1.0 : -1.0;
  // A swarm on the +perp side pushes along -perp: torque = -offset, and +offset from -perp.
  double offset = side * k_m_per_rad * wrap_half_pi(object.theta_rad - goal_theta_rad);
  if (clamp_m > 0) offset = std::clamp(offset, -clamp_m, clamp_m);
  return object.position() + offset * e;
}

/// The original's fixed-point (bang-bang) law behind Fig. 3's data.
inline Vec2 orientation_goal_fixed_point(Pose object, double goal_theta_rad, double along_m, double across_m) {
  const double s = goal_theta_rad > std::numbers::pi / 2 ? 1.0 : (goal_theta_rad < std::numbers::pi / 2 ? -1.0 : 0.0);
  return object.position() + s * Vec2{-along_m * std::cos(object.theta_rad), -across_m * std::sin(object.theta_rad)};
}

}  // namespace gs
