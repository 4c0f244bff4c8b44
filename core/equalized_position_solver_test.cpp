// SPDX-License-Identifier: MIT
// physics.position_correction: Box2D 2.4.1's mass-weighted position correction against Box2dWeb
// 2.1a's equalized one, on a hand-built overlap and on the door preset.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/physics.h"
#include "core/world.h"

namespace gs {
namespace {

// One 0.2 m robot (0.126 kg) pressed 5 cm into the left face of a 2 x 4 m box of density 100
// (800 kg), centred on the face so that the contact normal passes through both centres.
struct Overlap {
  Vec2 robot_shift, object_shift;
  double separation_before_m, separation_after_m;
};

Overlap one_step(PositionCorrection mode) {
  Scenario s = load_scenario_text(R"(
[workspace]
width_m = 20.0
height_m = 20.0
[robots]
count = 1
radius_m = 0.2
[object]
kind = "rectangle"
length_m = 4.0
width_m = 2.0
x_m = 10.0
y_m = 10.0
theta_rad = 1.5707963267948966
density_kg_m2 = 100.0
)",
                                  "overlap.toml");
  s.physics.position_correction = mode;
  const Vec2 robot0{10.0 - 1.0 - 0.2 + 0.05, 10.0};
  Physics p(s, {robot0});
  const Pose o0 = p.object_pose();
  p.step();
  const Pose o1 = p.object_pose();
  const Vec2 r1 = p.robot_position(0);
  Overlap out;
  out.robot_shift = r1 - robot0;
  out.object_shift = o1.position() - o0.position();
  out.separation_before_m = (o0.x_m - 1.0) - (robot0.x + 0.2);
  out.separation_after_m = (o1.x_m - 1.0) - (r1.x + 0.2);
  return out;
}

TEST(PositionCorrection, Box2dSharesAnOverlapByInverseMass) {
  const Overlap o = one_step(PositionCorrection::box2d);
  EXPECT_NEAR(o.separation_before_m, -0.05, 1e-6);
  EXPECT_LT(o.robot_shift.x, -0.01);  // the robot is pushed out to the left
  // m_robot / m_box = 0.1257 / 800: the box takes 1.6e-4 of the correction.
  EXPECT_GT(o.object_shift.x, 0.0);
  EXPECT_LT(o.object_shift.x, 1e-3 * -o.robot_shift.x);
  EXPECT_GT(o.separation_after_m, o.separation_before_m + 0.01);
}

TEST(PositionCorrection, EqualizedMovesTheHeavyBoxAsFarAsTheRobot) {
  const Overlap o = one_step(PositionCorrection::equalized);
  EXPECT_LT(o.robot_shift.x, -0.005);
  // Every dynamic body counts as mass 1 and the normal passes through both centres: the two
  // shifts are equal and opposite.
  EXPECT_NEAR(o.object_shift.x, -o.robot_shift.x, 1e-3 * -o.robot_shift.x);
  EXPECT_NEAR(o.object_shift.y, 0.0, 1e-6);
  EXPECT_NEAR(o.robot_shift.y, 0.0, 1e-6);
  // The overlap is resolved down to Box2D's slop range (C = 0.2 (s + slop) per iteration).
  EXPECT_GT(o.separation_after_m, -0.02);
  EXPECT_GT(o.separation_after_m, o.separation_before_m + 0.03);
}

TEST(PositionCorrection, EqualizedIsBitReproducible) {
  const Overlap a = one_step(PositionCorrection::equalized), b = one_step(PositionCorrection::equalized);
  EXPECT_EQ(a.object_shift.x, b.object_shift.x);
  EXPECT_EQ(a.robot_shift.x, b.robot_shift.x);
}

// The door preset at the original's density of 100 kg/m^2 for 4 s (240 steps). The original door
// page re-run under its own engine turns the door 31.91 deg in 4 s at C = 5/8 L. Box2D's own correction leaves the
// 4,800 kg door almost still at that density; the equalized one turns it about as far as the original did, and the
// hinge holds.
double door_angle_after_4s_deg(PositionCorrection mode, double* hinge_error_m) {
  Scenario s = load_scenario("door");
  s.object.density_kg_m2 = 100.0;
  s.physics.position_correction = mode;
  World w(s);
  const double theta0 = w.measurement().object.theta_rad;
  double worst = 0.0;
  for (int k = 0; k < 240; ++k) {
    w.step();
    const Pose o = w.measurement().object;
    worst = std::max(
        worst, std::abs(std::hypot(o.x_m - s.object.pivot_x_m, o.y_m - s.object.pivot_y_m) - s.object.length_m / 2));
  }
  if (hinge_error_m) *hinge_error_m = worst;
  return std::abs(w.measurement().object.theta_rad - theta0) * 180.0 / std::numbers::pi;
}

TEST(PositionCorrection, DoorAtTheOriginalDensityTurnsAsInTheOriginalOnlyWhenEqualized) {
  double hinge_m = 1.0;
  const double equalized = door_angle_after_4s_deg(PositionCorrection::equalized, &hinge_m);
  const double box2d = door_angle_after_4s_deg(PositionCorrection::box2d, nullptr);
  std::printf("door at density 100, 4 s: equalized %.2f deg, box2d %.2f deg (original 31.91); hinge error %.4f m\n",
              equalized, box2d, hinge_m);
  EXPECT_NEAR(equalized, 31.91, 5.0);
  EXPECT_LT(box2d, 5.0);
  EXPECT_LT(hinge_m, 0.01);
}

}  // namespace
}  // namespace gs
