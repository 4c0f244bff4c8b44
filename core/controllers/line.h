// SPDX-License-Identifier: MIT
// Line following with perpendicular orientation, eqs. (8)-(9) of the paper (§IV.d).
//
// A line a x + b y + c = 0. Eq. (8) gives the point P on it nearest to the object's COM O.
// Eq. (9) as printed:
//   goal = O + K_p (O - P) + K_tau sgn(O - P) dtheta,   dtheta = goal_theta - O_theta,
// where sgn(O - P) is taken per coordinate ((O_x - P_x)/|O_x - P_x| in the paper), and
// goal_theta is the angle perpendicular to the line: the long axis along the line's normal.
// With K_p > 0 this places the goal on the far side of O from the line; see the report's list of
// discrepancies for how it behaves in simulation.
//
// line_goal_original() is the law the original simulation used for Fig. 5 (its Linear page), in
// the y-up frame: both terms projected on the long axis e = (cos O_theta, sin O_theta), |dtheta|
// in x and dtheta in y, K_p = 0.3, K_o = 10, and a clamp of 6.667 m with a signed, x-only test.
#pragma once

#include "core/geometry.h"

namespace gs {

struct Line {
  double a = 0.0, b = 1.0, c = 0.0;  ///< a x + b y + c = 0 (c in m)
};

/// Eq. (8): the point of the line nearest to o.
inline Vec2 nearest_point(const Line& l, Vec2 o) {
  const double n2 = l.a * l.a + l.b * l.b;
  return {(l.b * (l.b * o.x - l.a * o.y) - l.a * l.c) / n2, (l.a * (-l.b * o.x + l.a * o.y) - l.b * l.c) / n2};
}

/// The major-axis angle perpendicular to the line (along its normal), chosen within pi/2 of
/// `near_rad` (an axis has no direction).
double perpendicular_angle(const Line& l, double near_rad);

/// Eq. (9) as printed.
Vec2 line_goal_paper(Pose object, const Line& l, double goal_theta_rad, double k_p, double k_tau_m_per_rad);

/// The original simulation's law behind Fig. 5, in the y-up frame.
Vec2 line_goal_original(Pose object, const Line& l, double goal_theta_rad, double k_p, double k_o_m_per_rad,
                        double clamp_m);

}  // namespace gs
