// SPDX-License-Identifier: MIT
#include "core/stats.h"

#include <gtest/gtest.h>

namespace gs {
namespace {

TEST(Stats, PopulationMomentsAndMeanVelocity) {
  const std::vector<Vec2> p{{0, 0}, {2, 0}, {4, 3}};
  const std::vector<Vec2> v{{1, 0}, {0, 1}, {2, 2}};
  SwarmStats s = swarm_stats(p, v);
  EXPECT_DOUBLE_EQ(s.mean_m.x, 2.0);
  EXPECT_DOUBLE_EQ(s.mean_m.y, 1.0);
  EXPECT_DOUBLE_EQ(s.var_x_m2, 8.0 / 3);  // (4 + 0 + 4) / 3
  EXPECT_DOUBLE_EQ(s.var_y_m2, 2.0);      // (1 + 1 + 4) / 3
  EXPECT_DOUBLE_EQ(s.cov_xy_m2, 2.0);     // (2 + 0 + 4) / 3
  EXPECT_DOUBLE_EQ(s.mean_velocity_mps.x, 1.0);
  EXPECT_DOUBLE_EQ(s.mean_velocity_mps.y, 1.0);
}

TEST(Stats, ContactSetFollowsChainsOfRobots) {
  // 0 touches the object; 0-1-2 is a chain; 3-4 touch each other but not the chain.
  auto rho = contact_set(6, {{0, 1}, {1, 2}, {3, 4}}, {0});
  EXPECT_EQ(rho, (std::vector<std::uint8_t>{1, 1, 1, 0, 0, 0}));
  rho = contact_set(6, {{0, 1}, {1, 2}, {3, 4}}, {4, 5});
  EXPECT_EQ(rho, (std::vector<std::uint8_t>{0, 0, 0, 1, 1, 1}));
  rho = contact_set(3, {}, {});
  EXPECT_EQ(rho, (std::vector<std::uint8_t>{0, 0, 0}));
}

TEST(Stats, InputTorqueAndForceOfEq2And3) {
  // Robots at (1, 0) and (0, 1) engaged, (5, 5) not; u = (0, 2); about the origin:
  // (1, 0) x (0, 2) = 2, (0, 1) x (0, 2) = 0.
  const std::vector<Vec2> p{{1, 0}, {0, 1}, {5, 5}};
  const std::vector<std::uint8_t> rho{1, 1, 0};
  EXPECT_DOUBLE_EQ(input_torque(p, rho, {0, 2}, {0, 0}), 2.0);
  EXPECT_DOUBLE_EQ(input_torque(p, rho, {0, 2}, {1, 0}), -2.0);  // about (1, 0): (-1, 1) x (0, 2) = -2
  Vec2 f = input_force(rho, {0, 2});
  EXPECT_DOUBLE_EQ(f.x, 0.0);
  EXPECT_DOUBLE_EQ(f.y, 4.0);
}

}  // namespace
}  // namespace gs
