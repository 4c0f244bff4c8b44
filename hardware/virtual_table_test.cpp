// SPDX-License-Identifier: MIT
// VirtualTable: the kilobots follow the mask they are given, at the scenario's speed.
#include "hardware/virtual_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/scenario.h"
#include "core/world.h"

namespace gs::hardware {
namespace {

Vec2 mean_of(const TrackerFrame& f) {
  Vec2 m{0, 0};
  for (const auto& r : f.robots) m = m + Vec2{r.x_m, r.y_m};
  return (1.0 / double(f.robots.size())) * m;
}

TEST(VirtualTable, RobotsDriveTowardTheLitLightAtTheKilobotSpeed) {
  Scenario s = load_scenario("kilobot");
  s.kilobot.heading_noise_rad = 0;
  VirtualTable t(s);
  const Vec2 m0 = mean_of(t.frame());
  for (int k = 0; k < 600; ++k) t.step(0x04);  // E for 10 s
  const Vec2 m1 = mean_of(t.frame());
  // 1 cm/s after a 0.5 s response: about 9.5 cm east; the lights stand 3 m away, so nearly straight.
  EXPECT_NEAR(m1.x - m0.x, 0.095, 0.01);
  EXPECT_LT(std::abs(m1.y - m0.y), 0.02);
  for (int k = 0; k < 120; ++k) t.step(0);  // dark: they stop within a few response times
  const Vec2 m2 = mean_of(t.frame());
  for (int k = 0; k < 60; ++k) t.step(0);
  EXPECT_LT(std::hypot(mean_of(t.frame()).x - m2.x, mean_of(t.frame()).y - m2.y), 1e-3);
  EXPECT_EQ(t.frame().robots.size(), 24u);
  EXPECT_TRUE(t.frame().objects.empty());
}

TEST(VirtualTable, IsCoresLightsModeWorldOneStepBehind) {
  // The same motion rule, not a copy of it: with the lights held at E, the table after k + 1
  // steps (it starts dark, and a mask acts from the end of its step) is bit for bit the World
  // whose program lights E from the start, after k steps.
  Scenario s = load_scenario("kilobot");
  s.kilobot.heading_noise_rad = 0;
  Scenario w = s;
  w.kilobot.program_masks = {4};
  w.kilobot.program_period_s = 1000;
  World world(w);
  VirtualTable t(s);
  t.step(0x04);
  for (int k = 0; k < 300; ++k) {
    t.step(0x04);
    world.step();
  }
  const auto f = t.frame();
  const auto p = world.robot_positions();
  ASSERT_EQ(f.robots.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(f.robots[i].x_m, p[i].x) << i;
    EXPECT_EQ(f.robots[i].y_m, p[i].y) << i;
  }
  EXPECT_GT(f.robots[0].x_m - robot_start_positions(s)[0].x, 0.04);  // they did move east
  EXPECT_EQ(t.light_mask(), 0x04);
}

TEST(VirtualTable, ReportsTheDoorAndRefusesForceScenarios) {
  VirtualTable t(load_scenario("rig-door"));
  const auto f = t.frame();
  ASSERT_EQ(f.objects.size(), 1u);
  EXPECT_EQ(f.objects[0].name, "door");
  EXPECT_NEAR(f.objects[0].x_m, 0.02 + 0.455, 1e-6);
  EXPECT_EQ(f.robots.size(), 97u);
  EXPECT_THROW(VirtualTable(load_scenario("door")), Error);
}

}  // namespace
}  // namespace gs::hardware
