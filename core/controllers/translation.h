// SPDX-License-Identifier: MIT
// Straight translation while regulating the orientation, eq. (7) of the paper (§IV.c):
//   goal_x = O_x,  goal_y = O_y + K_tau * dtheta
// for a push toward +x. We write it for any push direction d (unit vector):
//   goal = O + K_tau (O_theta - goal_theta) perp(d),   perp(d) = d rotated by +90 deg.
// The goal sits on the object's COM along d, so a swarm coming from behind can never reach it and
// keeps pushing; the offset across d makes the push torque the object back to goal_theta.
//
// Sign: with counter-clockwise angles the error must be O_theta - goal_theta (a push on the
// +perp side turns the object clockwise). The paper's dtheta = goal_theta - O_theta is right in
// its clockwise screen angles (the original Fig. 4 page used O_theta - goal_theta in those) and
// destabilising in ours; see the report's list of discrepancies.
// The axis error is wrapped to (-pi/2, pi/2]: a major axis has no direction.
#pragma once

#include <algorithm>

#include "core/geometry.h"

namespace gs {

/// Eq. (7). k_tau_m_per_rad = K_tau (original 7 m/rad); push_dir_rad = angle of d from +x;
/// clamp_m > 0 limits the offset across d (keeping the goal inside the object, so that a large
/// angle error does not give the swarm a reachable goal beside it); 0 = no clamp, as eq. (7).
inline Vec2 translation_goal(Pose object, double goal_theta_rad, double k_tau_m_per_rad, double push_dir_rad,
                             double clamp_m = 0.0) {
  const double err = wrap_half_pi(object.theta_rad - goal_theta_rad);
  double offset = k_tau_m_per_rad * err;
  if (clamp_m > 0) offset = std::clamp(offset, -clamp_m, clamp_m);
  return object.position() + offset * perp(dir(push_dir_rad));
}

}  // namespace gs
