// SPDX-License-Identifier: MIT
// The kilobot rig and lights mode: light geometry, the light choice, the first-order response in
// Box2D, heading noise, the light_mask column, and that force mode is untouched.
#include "core/kilobot.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/csv.h"
#include "core/error.h"
#include "core/run.h"
#include "core/world.h"

namespace gs {
namespace {

TEST(Kilobot, DefaultLightsAreTheVerticesOfA6mSquareCentredOnTheTable) {
  RigDef rig;
  auto l = kilobot::light_positions(rig);
  const double cx = 0.75, cy = 0.6;
  const double want[8][2] = {{0, 3}, {3, 3}, {3, 0}, {3, -3}, {0, -3}, {-3, -3}, {-3, 0}, {-3, 3}};
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(l[k].x_m, cx + want[k][0], 1e-12) << kilobot::light_name(k);
    EXPECT_NEAR(l[k].y_m, cy + want[k][1], 1e-12) << kilobot::light_name(k);
    EXPECT_EQ(l[k].z_m, 1.5);
  }
  rig.light_x_m = {1, 2, 3, 4, 5, 6, 7, 8};
  rig.light_y_m = rig.light_z_m = rig.light_x_m;
  EXPECT_EQ(kilobot::light_positions(rig)[6].x_m, 7.0);
}

TEST(Kilobot, NearestLightOfTheInputDirection) {
  KilobotDef kb;
  EXPECT_EQ(kilobot::choose_lights(kb, {0, 1}, 0), 1u);       // N
  EXPECT_EQ(kilobot::choose_lights(kb, {1, 1}, 0), 2u);       // NE
  EXPECT_EQ(kilobot::choose_lights(kb, {1, -0.2}, 0), 4u);    // E
  EXPECT_EQ(kilobot::choose_lights(kb, {-1, -1.1}, 0), 32u);  // SW
  EXPECT_EQ(kilobot::choose_lights(kb, {-1, 0.3}, 0), 64u);   // W
  EXPECT_EQ(kilobot::choose_lights(kb, {-0.5, 1}, 0), 128u);  // NW (angle 116.6 deg)
  EXPECT_EQ(kilobot::choose_lights(kb, {0, 0}, 0), 0u);
}

TEST(Kilobot, SharedLightsSplitThePeriodByAngularCloseness) {
  KilobotDef kb;
  kb.light_choice = LightChoice::share;
  kb.share_period_s = 1.0;
  const Vec2 u = dir(rad(10));  // between E (0 deg, closer) and NE (45 deg)
  int n_e = 0, n_ne = 0;
  for (int i = 0; i < 1000; ++i) {
    unsigned m = kilobot::choose_lights(kb, u, 3.0 + i * 0.001);
    n_e += m == 4u;
    n_ne += m == 2u;
  }
  EXPECT_EQ(n_e + n_ne, 1000);
  EXPECT_NEAR(n_e / 1000.0, 35.0 / 45.0, 0.002);
}

TEST(Kilobot, DirectionCombinesLitLightsByInverseSquareIntensity) {
  auto l = kilobot::light_positions(RigDef{});
  Vec2 p{0.75, 0.6};  // the centre: N alone points +y
  Vec2 d = kilobot::light_direction(l, p, 1u);
  EXPECT_NEAR(d.x, 0, 1e-12);
  EXPECT_NEAR(d.y, 1, 1e-12);
  // N and S cancel at the centre; off-centre toward N the nearer N light wins.
  EXPECT_EQ(norm(kilobot::light_direction(l, p, 1u | 16u)), 0.0);
  d = kilobot::light_direction(l, {0.75, 1.0}, 1u | 16u);
  EXPECT_NEAR(d.y, 1, 1e-12);
  // N + E at the centre: 45 degrees (equal distances).
  d = kilobot::light_direction(l, p, 1u | 4u);
  EXPECT_NEAR(d.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(d.y, std::sqrt(0.5), 1e-12);
  EXPECT_EQ(norm(kilobot::light_direction(l, p, 0u)), 0.0);
}

Scenario one_kilobot(double tau, double noise = 0.0) {
  Scenario s = load_scenario("kilobot");
  s.robots.count = 1;
  s.robots.layout = Layout::grid;
  s.robots.grid_x0_m = 0.75;
  s.robots.grid_y0_m = 0.1;
  s.kilobot.response_time_s = tau;
  s.kilobot.heading_noise_rad = noise;
  s.kilobot.program_masks = {1};  // N for ever
  return s;
}

TEST(Kilobot, FirstOrderResponseToTheTerminalSpeed) {
  for (double tau : {0.3, 1.0}) {
    World w(one_kilobot(tau));
    EXPECT_EQ(w.light_mask(), 1);
    const long k_tau = std::lround(tau / w.scenario().physics.dt_s);
    Vec2 p0 = w.robot_positions()[0];
    for (long k = 0; k < k_tau; ++k) w.step();
    const double v_tau = w.measurement().swarm.mean_velocity_mps.y;
    EXPECT_NEAR(v_tau / 0.01, 1 - std::exp(-1.0), 2e-3) << tau;  // float32 Box2D
    while (w.time_s() < 8.0 - 1e-9) w.step();
    EXPECT_NEAR(w.measurement().swarm.mean_velocity_mps.y, 0.01, 2e-5);
    // Position: the integral of the response, y = v (t - tau (1 - exp(-t/tau))), to 1 %.
    const double t = w.time_s();
    const double want = 0.01 * (t - tau * (1 - std::exp(-t / tau)));
    EXPECT_NEAR(w.robot_positions()[0].y - p0.y, want, 0.01 * want) << tau;
    EXPECT_NEAR(w.robot_positions()[0].x, 0.75, 1e-5);
  }
}

TEST(Kilobot, HeadingNoiseKeepsTheMeanSpeedAndSpreadsTheHeading) {
  World w(one_kilobot(0.5, 0.4));
  Vec2 p0 = w.robot_positions()[0];
  while (w.time_s() < 20.0 - 1e-9) w.step();
  const Vec2 d = w.robot_positions()[0] - p0;
  const double want = 0.01 * (20 - 0.5);
  EXPECT_NEAR(d.y, want, 0.02 * want);
  EXPECT_GT(std::abs(d.x), 1e-6);  // the noise moved it sideways
  EXPECT_LT(std::abs(d.x), 0.01);
}

TEST(Kilobot, LightsModeStreerTheSwarmAndLogsTheMask) {
  const auto dir = (std::filesystem::path(testing::TempDir()) / "gs_kilobot_run").string();
  std::filesystem::remove_all(dir);
  Scenario s = load_scenario("kilobot");
  s.run.duration_s = 20;
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  o.keep_rows = true;
  RunResult r = run_scenario(s, o);
  // The mean moves toward the goal at the north-east, with NE lit once it heads there.
  EXPECT_GT(r.rows.back().swarm.mean_m.x, r.rows.front().swarm.mean_m.x + 0.1);
  EXPECT_GT(r.rows.back().swarm.mean_m.y, r.rows.front().swarm.mean_m.y + 0.1);
  CsvReader t(dir + "/trajectory.csv");
  EXPECT_EQ(t.header().back(), "light_mask");
  const int c = t.require("light_mask");
  int ne = 0, rows = 0;
  while (t.next()) {
    auto m = t.integer(c);
    EXPECT_TRUE(m == 1 || m == 2 || m == 4) << m;
    ne += m == 2;
    ++rows;
  }
  EXPECT_GT(ne, rows / 2);
}

TEST(Kilobot, ForceModeHasNoMaskAndAnEmptyColumn) {
  const auto dir = (std::filesystem::path(testing::TempDir()) / "gs_kilobot_force").string();
  std::filesystem::remove_all(dir);
  Scenario s = load_scenario("door", {"run.duration_s=0.2"});
  World w(s);
  EXPECT_EQ(w.light_mask(), -1);
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  run_scenario(s, o);
  CsvReader t(dir + "/trajectory.csv");
  const int c = t.require("light_mask");
  ASSERT_TRUE(t.next());
  EXPECT_EQ(t.cell(c), "");
}

TEST(Kilobot, ProgramMasksMustBeMasks) {
  EXPECT_THROW(load_scenario("kilobot", {"kilobot.program_masks=[1, 256]"}), Error);
  EXPECT_THROW(load_scenario("kilobot", {"kilobot.program_masks=[1.5]"}), Error);
  EXPECT_THROW(load_scenario("kilobot", {"rig.light_x_m=[1, 2]"}), Error);
  EXPECT_NO_THROW(load_scenario("kilobot", {"kilobot.program_masks=[1, 255, 0]"}));
}

}  // namespace
}  // namespace gs
