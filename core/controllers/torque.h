// SPDX-License-Identifier: MIT
// Pure torque control of a hinged door, eq. (5) of the paper (§IV.a).
//
// The swarm mean is steered to the point C along the door from the pivot:
//   goal = pivot + C (cos O_theta, sin O_theta)
// with O_theta the door's major-axis angle from +x, pointing from the pivot to the free end.
// (The paper prints goal = O + C (sin O_theta, cos O_theta) with O_theta measured from the
// vertical; both describe the same point once O is the pivot: see the report's list of
// discrepancies.)
//
// The original simulation measured from the door's centre of mass instead, with length
// l = C - L/2 and a small lateral angle a = atan2(0.5 m, L/2) that puts the goal just ahead of the
// door's pushed face: goal = COM + l (cos(O_theta - a), sin(O_theta - a)). That is
// torque_goal_original(), the named option controller.torque.law = "original".
#pragma once

#include <cmath>

#include "core/geometry.h"

namespace gs {

/// Eq. (5), measured from the pivot. C_m = C (m), e.g. 5/8 L = 7.5 m for the 12 m door.
inline Vec2 torque_goal(Vec2 pivot_m, double theta_rad, double C_m) { return pivot_m + C_m * dir(theta_rad); }

/// The original Fig. 2 page's variant: from the COM, with the lateral angle.
inline Vec2 torque_goal_original(Vec2 com_m, double theta_rad, double length_m, double C_m) {
  const double l = C_m - length_m / 2;
  const double a = std::atan2(0.5, length_m / 2);
  return com_m + l * dir(theta_rad - a);
}

}  // namespace gs
