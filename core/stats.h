// SPDX-License-Identifier: MIT
// Swarm statistics: what a global-input controller may measure (mean, variance, covariance,
// mean velocity), the contact indicator rho_i of eq. (2), and the input torque and force that
// eqs. (2)-(3) attribute to the engaged robots. Pure functions of positions and contacts.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace gs {

/// Population statistics (divide by N), as the original simulations used.
struct SwarmStats {
  Vec2 mean_m;
  double var_x_m2 = 0.0, var_y_m2 = 0.0, cov_xy_m2 = 0.0;
  Vec2 mean_velocity_mps;
};

SwarmStats swarm_stats(std::span<const Vec2> positions_m, std::span<const Vec2> velocities_mps);

/// rho_i of eq. (2): 1 if robot i touches the object, or touches a chain of robots one of which
/// does; else 0. A breadth-first search from the robots on the object over robot-robot contacts.
std::vector<std::uint8_t> contact_set(int robot_count, const std::vector<std::pair<int, int>>& robot_pairs,
                                      const std::vector<int>& robots_on_object);

/// Eq. (2): tau = sum_i rho_i (P_i - O) x F_i, with F_i = u for every robot (N m, counter-
/// clockwise positive; the paper writes F x r, the opposite sign convention). O = `about`.
double input_torque(std::span<const Vec2> positions_m, std::span<const std::uint8_t> rho, Vec2 u_N, Vec2 about);
/// Eq. (3): F = sum_i rho_i F_i = (number engaged) * u (N).
Vec2 input_force(std::span<const std::uint8_t> rho, Vec2 u_N);

}  // namespace gs
