// SPDX-License-Identifier: MIT
// The World on small hand-built models, written inline next to their assertions.
#include "core/world.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.h"

namespace gs {
namespace {

// Four robots in a 2 x 2 grid (centres 0.5 m apart: they do not touch each other) to the left of
// a 2 x 4 m rectangle whose left face touches the right column. No input.
Scenario small_world(double pitch_m) {
  return load_scenario_text(R"(
[workspace]
width_m = 10.0
height_m = 10.0
[robots]
count = 4
radius_m = 0.2
grid_x0_m = 2.0
grid_y0_m = 4.0
grid_columns = 2
grid_pitch_m = )" + std::to_string(pitch_m) +
                                R"(
[object]
kind = "rectangle"
length_m = 4.0
width_m = 2.0
theta_rad = 1.5707963267948966
)" + "x_m = " + std::to_string(2.0 + pitch_m + 0.2 + 1.0) +
                                R"(
y_m = 4.25
[controller]
type = "mean"
kp_N_per_m = 0.0
kd_N_s_per_m = 0.0
[controller.hysteresis]
enabled = false
)",
                            "small.toml");
}

TEST(World, ContactSetOnlyRobotsTouchingTheObject) {
  World w(small_world(0.5));
  w.step();
  // Robots 1 and 3 (right column) touch the object; 0 and 2 touch nothing.
  EXPECT_EQ(std::vector<std::uint8_t>(w.contact_set().begin(), w.contact_set().end()),
            (std::vector<std::uint8_t>{0, 1, 0, 1}));
  EXPECT_EQ(w.n_contact(), 2);
}

TEST(World, ContactSetThroughChainsOfTouchingRobots) {
  World w(small_world(0.39));  // pitch just under the diameter: the 2 x 2 block touches itself
  w.step();
  EXPECT_EQ(w.n_contact(), 4);
}

TEST(World, UniformForceMovesEveryRobotAlikeAndOverdampedForgetsVelocity) {
  Scenario s = load_scenario_text(R"(
[workspace]
width_m = 20.0
height_m = 20.0
[robots]
count = 3
grid_x0_m = 5.0
grid_y0_m = 5.0
grid_columns = 1
grid_pitch_m = 2.0
[object]
kind = "none"
[controller]
type = "mean"
[controller.mean]
goal_x_m = 15.0
goal_y_m = 7.0
[controller.hysteresis]
enabled = false
)",
                                  "free.toml");
  World w(s);
  // Mean (5, 7), goal (15, 7): u = 12 * (10, 0) = (120, 0) N on each robot.
  EXPECT_NEAR(w.command().u_N.x, 120.0, 1e-9);
  EXPECT_NEAR(w.command().u_N.y, 0.0, 1e-9);
  w.step();
  // A free robot starting at rest under u moves h^2 u / (m (1 + h c)) in one step: Box2D 2.4's
  // damping v / (1 + h c) after the force's h u / m, then one step at that velocity.
  const double h = 1.0 / 60, m = 0.2 * 0.2 * std::numbers::pi, c = s.physics.robot_damping_per_s;
  const double dx = h * h * 120.0 / (m * (1 + h * c));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(w.robot_positions()[std::size_t(i)].x, 5.0 + dx, 1e-4) << i;
    EXPECT_NEAR(w.robot_positions()[std::size_t(i)].y, 5.0 + 2.0 * i, 1e-5) << i;
  }
  EXPECT_NEAR(w.measurement().swarm.mean_velocity_mps.x, dx / h, 1e-3);
}

// Four robots in a column push a 4 kg box with about 4 x 8 N. Coulomb ground friction through
// Box2D's friction joint holds it when mu m g (196 N at mu = 5) exceeds the push, not at mu = 0.1.
double pushed_box_travel_m(double mu) {
  Scenario s = load_scenario_text(R"(
[workspace]
width_m = 20.0
height_m = 10.0
[robots]
count = 4
grid_x0_m = 2.0
grid_y0_m = 4.0
grid_columns = 1
grid_pitch_m = 0.4
[object]
kind = "rectangle"
length_m = 4.0
width_m = 1.0
x_m = 2.7
y_m = 4.6
theta_rad = 1.5707963267948966
density_kg_m2 = 1.0
[physics]
object_contact = "coulomb"
[controller]
type = "mean"
kp_N_per_m = 0.5
[controller.mean]
goal_x_m = 18.0
goal_y_m = 4.6
[controller.hysteresis]
enabled = false
)",
                                  "coulomb.toml", {"physics.object_ground_friction=" + std::to_string(mu)});
  World w(s);
  for (int k = 0; k < 60; ++k) w.step();
  return w.measurement().object.x_m - 2.7;
}

TEST(World, CoulombGroundFrictionHoldsOrYields) {
  EXPECT_LT(pushed_box_travel_m(5.0), 0.01);
  EXPECT_GT(pushed_box_travel_m(0.1), 0.3);
}

TEST(World, DampedDynamicsCarryVelocityToTheTerminalSpeed) {
  // One free robot, force u = 0.001 * (1000 - x) ~ 1 N, damped dynamics: the discrete Box2D update
  // v <- (v + h u / m) / (1 + h c) approaches u / (m c) = 7.8 m/s with time constant 1/c.
  Scenario s = load_scenario_text(R"(
[workspace]
width_m = 100.0
height_m = 10.0
[robots]
count = 1
grid_x0_m = 2.0
grid_y0_m = 5.0
[object]
kind = "none"
[physics]
robot_dynamics = "damped"
[controller]
type = "mean"
kp_N_per_m = 0.001
kd_N_s_per_m = 0.0
[controller.mean]
goal_x_m = 1000.0
goal_y_m = 5.0
[controller.hysteresis]
enabled = false
)",
                                  "damped.toml");
  World w(s);
  const double h = s.physics.dt_s, c = s.physics.robot_damping_per_s, m = 0.2 * 0.2 * std::numbers::pi;
  double v = 0.0;
  for (int k = 0; k < 120; ++k) {
    const double u = w.command().u_N.x;
    w.step();
    v = (v + h * u / m) / (1 + h * c);
  }
  EXPECT_NEAR(w.measurement().swarm.mean_velocity_mps.x, v, 1e-3 * v);
  EXPECT_GT(v, 6.0);  // two time constants: about 1 - e^-2 of the terminal speed
}

TEST(World, RobotsOutsideTheWallsAreRejected) {
  EXPECT_THROW(World(load_scenario_text("[robots]\ngrid_x0_m = 0.1\n", "out.toml")), Error);
}

TEST(World, RandomLayoutIsSeededAndNonOverlapping) {
  Scenario s = load_scenario("door", {"robots.layout=random", "robots.box_x0_m=1.0", "robots.box_x1_m=8.0",
                                      "robots.box_y0_m=12.0", "robots.box_y1_m=20.0", "run.seed=7"});
  auto a = robot_start_positions(s), b = robot_start_positions(s);
  ASSERT_EQ(a.size(), 144u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE(norm(a[i] - a[j]), 0.4 - 1e-12);
  }
  s.run.seed = 8;
  EXPECT_NE(robot_start_positions(s)[0].x, a[0].x);
}

}  // namespace
}  // namespace gs

namespace gs {
namespace {

bool same_positions(const World& a, const World& b) {
  auto pa = a.robot_positions(), pb = b.robot_positions();
  if (pa.size() != pb.size()) return false;
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa[i].x != pb[i].x || pa[i].y != pb[i].y) return false;
  const Pose oa = a.measurement().object, ob = b.measurement().object;
  return oa.x_m == ob.x_m && oa.y_m == ob.y_m && oa.theta_rad == ob.theta_rad;
}

// An outside controller that repeats the scenario's own decision each step reproduces step()
// bit for bit, Brownian noise included (its draws stay in order).
TEST(WorldInput, ForceOverrideWithTheControllersForceIsStep) {
  const Scenario s = load_scenario("door", {"noise.brownian_force_N=0.5"});
  World a(s), b(s);
  for (int k = 0; k < 120; ++k) {
    a.step();
    b.step_with_force(b.command().u_N);
    ASSERT_TRUE(same_positions(a, b)) << "step " << k + 1;
  }
  EXPECT_EQ(b.step_index(), 120);
  EXPECT_EQ(b.command().u_N.x, a.command().u_N.x);
}

// Another force moves the swarm by it: with u = (0, 0) and overdamped robots nothing moves but
// what the noise does (none here), while step() moves them.
TEST(WorldInput, ForceOverrideReplacesTheControllersForce) {
  const Scenario s = load_scenario("door");
  World a(s), b(s);
  const std::vector<Vec2> start(b.robot_positions().begin(), b.robot_positions().end());
  for (int k = 0; k < 30; ++k) {
    a.step();
    b.step_with_force({0.0, 0.0});
  }
  EXPECT_EQ(b.robot_positions()[0].x, start[0].x);
  EXPECT_EQ(b.robot_positions()[0].y, start[0].y);
  EXPECT_NE(a.robot_positions()[0].x, start[0].x);
  // A steady push to +x of 2 N on robots of 0.1257 kg, velocity reset every step: each step moves
  // a free robot by dt^2 F / m (semi-implicit Euler) less Box2D's damping v / (1 + dt c), 30 steps
  // by 30 times that.
  World c(s);
  const double x0 = c.robot_positions()[0].x;
  for (int k = 0; k < 30; ++k) c.step_with_force({2.0, 0.0});
  const double m = s.robots.density_kg_m2 * std::numbers::pi * s.robots.radius_m * s.robots.radius_m;
  const double dt = s.physics.dt_s;
  EXPECT_NEAR(c.robot_positions()[0].x - x0, 30 * dt * dt * 2.0 / m / (1 + dt * s.physics.robot_damping_per_s),
              1e-5);  // Box2D keeps float32 positions
}

TEST(WorldInput, WrongInputKindOrNonFiniteForceThrowsWithoutStepping) {
  World f(load_scenario("door"));
  EXPECT_THROW(f.step_with_lights(5), Error);
  EXPECT_THROW(f.step_with_force({std::nan(""), 0.0}), Error);
  EXPECT_THROW(f.step_with_force({0.0, INFINITY}), Error);
  EXPECT_EQ(f.step_index(), 0);
  World l(load_scenario("kilobot"));
  EXPECT_THROW(l.step_with_force({1.0, 0.0}), Error);
  EXPECT_THROW(l.step_with_lights(256), Error);
  EXPECT_THROW(l.step_with_lights(-1), Error);
  EXPECT_EQ(l.step_index(), 0);
}

// Lights mode: the controller's own mask given back is step() bit for bit (heading noise on);
// another mask drives the robots toward other lights.
TEST(WorldInput, LightsOverride) {
  const Scenario s = load_scenario("kilobot", {"kilobot.heading_noise_rad=0.2"});
  World a(s), b(s), c(s);
  for (int k = 0; k < 60; ++k) {
    a.step();
    b.step_with_lights(b.light_mask());
    c.step_with_lights(0x04);  // E
    ASSERT_TRUE(same_positions(a, b)) << "step " << k + 1;
  }
  double dx = 0;
  const World fresh(s);  // robot_positions() is a view into the World: keep it alive
  const auto p0 = fresh.robot_positions();
  std::vector<Vec2> start(p0.begin(), p0.end());
  for (std::size_t i = 0; i < start.size(); ++i) dx += c.robot_positions()[i].x - start[i].x;
  EXPECT_GT(dx / double(start.size()), 0.0);  // toward the east light
}

}  // namespace
}  // namespace gs
