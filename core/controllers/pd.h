// SPDX-License-Identifier: MIT
// PD control of the swarm mean, eq. (4) of the paper:
//   u = K_p (goal - mean) + K_d (0 - mean_velocity)
// The result is the force (N) applied to EVERY robot: no saturation, no scaling by the robot
// count, as in the original simulations, whose gains were K_p = 12 N/m, K_d = 0.5 N s/m.
#pragma once

#include "core/geometry.h"

namespace gs {

inline Vec2 pd_force(Vec2 goal_m, Vec2 mean_m, Vec2 mean_velocity_mps, double kp_N_per_m, double kd_N_s_per_m) {
  return kp_N_per_m * (goal_m - mean_m) - kd_N_s_per_m * mean_velocity_mps;
}

}  // namespace gs
