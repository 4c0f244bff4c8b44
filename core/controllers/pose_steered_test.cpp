// SPDX-License-Identifier: MIT
// The steered Alg. 2 (controllers/pose_steered.h) piece by piece, on small hand-built states.
#include "core/controllers/pose_steered.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/controllers/controller_testing.h"
#include "core/controllers/task.h"

namespace gs {
namespace {

using std::numbers::pi;

const PoseWorkspace kWs;    // 74.67 x 42 m, 12 m object, 60 Hz
constexpr double kB = 2.0;  // the preset object's half-width

using controller_testing::meas;

PoseDef goal(double x, double y, double theta) {
  return controller_testing::pose_goal(PoseVariant::steered, x, y, theta);
}

TEST(Alg2Steered, FinalLineRunsAcrossTheGoalAxisAndStopsShortOfTheWalls) {
  // Goal axis along x: the line of travel is along y. Going +y (sign +1 gives perp(+x) = +y),
  // the run-up lies below G. The object's footprint (half-width 2 along y) and the swarm behind it
  // (a disc of radius 2.5 centred 2 + 2 + 2.5 = 6.5 m behind the centre) must stay 1 m above y = 0:
  // t <= 20 - 1 - 6.5 - 2.5 = 10.
  const SteerLine l = pose_steered_final_line(goal(40, 20, 0), kWs, kB, 1.0);
  EXPECT_NEAR(l.u.x, 0.0, 1e-12);
  EXPECT_NEAR(l.u.y, 1.0, 1e-12);
  EXPECT_NEAR(l.t_max, 10.0, 1e-9);
  // The other way the room is 42 - 20 - 1 - 9 = 12.
  EXPECT_NEAR(pose_steered_final_line(goal(40, 20, 0), kWs, kB, -1.0).t_max, 12.0, 1e-9);
}

TEST(Alg2Steered, PIsTheNearestPointMovedBackToTheRunUp) {
  const PoseDef c = goal(40, 25, 0);
  const SteerLine l = pose_steered_final_line(c, kWs, kB, 1.0);  // travel +y, t_max = 25 - 10 = 15
  ASSERT_NEAR(l.t_max, 15.0, 1e-9);
  // Far back (13 m before G): P is the nearest point, (40, 12).
  Vec2 P = pose_steered_P(c.steer, l, {30, 12});
  EXPECT_NEAR(P.x, 40.0, 1e-9);
  EXPECT_NEAR(P.y, 12.0, 1e-9);
  // Near G (3 m before it): moved back to the 10 m run-up, (40, 15).
  P = pose_steered_P(c.steer, l, {45, 22});
  EXPECT_NEAR(P.y, 15.0, 1e-9);
  // Beyond the walls' bound (23 m before G): clamped to t_max, (40, 10).
  P = pose_steered_P(c.steer, l, {40, 2});
  EXPECT_NEAR(P.y, 10.0, 1e-9);
}

TEST(Alg2Steered, TravelsTheWayWithTheShorterApproach) {
  const PoseDef c = goal(40, 20, 0);
  EXPECT_EQ(pose_steered_choose_sign(c, kWs, kB, {40, 5}), 1.0);    // below G: go up
  EXPECT_EQ(pose_steered_choose_sign(c, kWs, kB, {40, 35}), -1.0);  // above: go down
}

TEST(Alg2Steered, CarrotLeadsAlongTheLine) {
  const PoseDef c = goal(40, 20, 0);
  const SteerLine l = pose_steered_final_line(c, kWs, kB, 1.0);
  // Phase 0, far from P: the carrot is P itself; near P it slides on along the line.
  Vec2 k = pose_steered_carrot(c.steer, l, {20, 8}, {40, 8}, 0);
  EXPECT_NEAR(k.x, 40.0, 1e-9);
  EXPECT_NEAR(k.y, 8.0, 1e-9);
  k = pose_steered_carrot(c.steer, l, {38, 8}, {40, 8}, 0);  // 2 m from P: 3 m on
  EXPECT_NEAR(k.y, 11.0, 1e-9);
  // Phase 1: lookahead (5 m) ahead of the projection, even past G.
  k = pose_steered_carrot(c.steer, l, {41, 18}, {40, 10}, 1);
  EXPECT_NEAR(k.x, 40.0, 1e-9);
  EXPECT_NEAR(k.y, 23.0, 1e-9);
}

TEST(Alg2Steered, PushPointOffsetTurnsTowardTheCarrot) {
  SteerDef s;
  // A push at +s perp(d) turns the object clockwise; a carrot to the left (CCW, e > 0) needs s < 0.
  EXPECT_NEAR(pose_steered_offset_m(s, 0.25), -2.0, 1e-12);  // -8 m/rad x 0.25 rad
  EXPECT_NEAR(pose_steered_offset_m(s, -2.0), 4.0, 1e-12);   // clamped
}

TEST(Alg2Steered, RouteGoesRoundTheObjectByTheShorterSide) {
  const Pose o{40, 20, 0};  // long axis along x: 12 x 4 m
  // From below to above: through the object is blocked; round the nearer (left) end.
  const Vec2 wp = pose_steered_route(o, 6, 2, 1.5, kWs, {36, 14}, {36, 26});
  EXPECT_NEAR(wp.x, 40 - 7.5, 1e-9);
  EXPECT_NEAR(wp.y, 20 - 3.5, 1e-9);
  // A clear way is taken straight.
  const Vec2 straight = pose_steered_route(o, 6, 2, 1.5, kWs, {30, 14}, {50, 14});
  EXPECT_NEAR(straight.x, 50.0, 1e-12);
  // Pressed on the lower face and going elsewhere below it: straight, without leaving first.
  const Vec2 along = pose_steered_route(o, 6, 2, 1.5, kWs, {40, 17.7}, {44, 15});
  EXPECT_NEAR(along.x, 44.0, 1e-12);
}

TEST(Alg2Steered, RegatherCornerAvoidsTheObjectsCornerAndTheWayThroughIt) {
  // Object near (0, 0), swarm just right of it at (20, 4): (0, 0) is nearest but lies by the
  // object, and the way to (0, H) passes through it; so (W, 0).
  EXPECT_EQ(pose_steered_corner(kWs, {10, 8, 0}, 6, 2, {20, 4}, {20, 6}), 1);
  // Object in the middle, swarm on its left: the nearer left corner.
  EXPECT_EQ(pose_steered_corner(kWs, {37, 21, pi / 2}, 6, 2, {20, 5}, {30, 21}), 0);
}

TEST(Alg2Steered, PushesOnTheFaceTowardTheCarrotAndRepositionsFirst) {
  const PoseDef c = goal(40, 30, 0);  // travel +y; the object below G, on the line: phase 2 at once
  HysteresisDef h;
  ControllerState st;
  // Object at (40, 14) with its axis along x; swarm above it: the push must come from below, so
  // the swarm goes round an end (off the straight way down through the object).
  Command cmd = alg2_steered(c, kWs, kB, meas({40, 14, 0}, {40, 18.5}), st, h);
  EXPECT_EQ(cmd.mode, Mode::reposition);
  EXPECT_NEAR(cmd.push_dir.y, 1.0, 1e-9);
  EXPECT_GT(std::abs(cmd.goal_m.x - 40.0), 1.0);
  // Swarm below the face: engaged, the goal is above its mean (toward the face), at most the cap.
  cmd = alg2_steered(c, kWs, kB, meas({40, 14, 0}, {40, 11}), st, h);
  EXPECT_EQ(cmd.mode, Mode::follow);
  EXPECT_GT(cmd.goal_m.y, 11.0);
  EXPECT_LE(norm(cmd.goal_m - Vec2{40, 11}), c.steer.push_cap_m + 1e-9);
}

TEST(Alg2Steered, SwitchesToTheFinalLineNearP) {
  const PoseDef c = goal(40, 30, 0);  // P for an object 16 m below G: its nearest point (40, 14)
  HysteresisDef h;
  ControllerState st;
  Command cmd = alg2_steered(c, kWs, kB, meas({30, 14, 0}, {30, 11}), st, h);
  EXPECT_EQ(st.phase, 0);  // |P - O| = 10 m; the auxiliary line through P (lines 7-10)
  const Line aux = alg2_auxiliary_line(c, {40, 14});
  EXPECT_NEAR(cmd.line.c, aux.c, 1e-9);
  cmd = alg2_steered(c, kWs, kB, meas({38, 14, 0}, {38, 11}), st, h);
  EXPECT_EQ(st.phase, 1);  // |P - O| = 2 < switch_m = 3 (lines 12-13): the final line (line 14)
  const Line fin = alg2_final_line(c);
  EXPECT_NEAR(cmd.line.a, fin.a, 1e-12);
  EXPECT_NEAR(cmd.line.c, fin.c, 1e-9);
}

TEST(Alg2Steered, TrimsTheAxisOnTheGoalThenHoldsAwayFromTheFace) {
  const PoseDef c = goal(40, 30, 0);
  HysteresisDef h;
  ControllerState st;
  alg2_steered(c, kWs, kB, meas({40, 20, 0}, {40, 17}), st, h);  // phase 1 at once
  ASSERT_EQ(st.phase, 1);
  // On G with the axis 6 deg counter-clockwise of the goal: trim (orient) by a push at the end
  // that turns it clockwise (torque = -s F, so the offset along perp(+y) = -x is positive: x < 40).
  Command cmd = alg2_steered(c, kWs, kB, meas({40, 29.8, 6 * pi / 180}, {40, 27}), st, h);
  EXPECT_EQ(cmd.mode, Mode::orient);
  EXPECT_LT(cmd.goal_m.x, 40.0);
  // Within done_m and done_rad: done; the swarm backs away from the face (down).
  cmd = alg2_steered(c, kWs, kB, meas({40.2, 29.9, 1 * pi / 180}, {40, 27}), st, h);
  st.mode = cmd.mode;
  EXPECT_EQ(cmd.mode, Mode::done);
  EXPECT_LT(cmd.goal_m.y, 27.0);
  // Nudged to 0.8 m: still done (resume at 0.9 m); at 1.2 m the approach restarts.
  cmd = alg2_steered(c, kWs, kB, meas({40.8, 29.9, 0}, {40, 24}), st, h);
  st.mode = cmd.mode;
  EXPECT_EQ(cmd.mode, Mode::done);
  cmd = alg2_steered(c, kWs, kB, meas({41.2, 29.9, 0}, {40, 24}), st, h);
  EXPECT_NE(cmd.mode, Mode::done);
  EXPECT_EQ(st.phase, 0);
}

TEST(Alg2Steered, SpreadSwarmRegathersInACornerUntilCompact) {
  const PoseDef c = goal(40, 30, 0);
  HysteresisDef h;  // the pose preset's thresholds
  h.enabled = true;
  h.var_max_m2 = 9.0;
  h.var_min_m2 = 4.0;
  ControllerState st;
  Command cmd = alg2_steered(c, kWs, kB, meas({40, 14, 0}, {20, 10}, 12.0, 12.0), st, h);
  EXPECT_EQ(cmd.mode, Mode::regather);
  EXPECT_EQ(st.corner, 0);
  cmd = alg2_steered(c, kWs, kB, meas({40, 14, 0}, {3, 3}, 6.0, 6.0), st, h);
  EXPECT_EQ(cmd.mode, Mode::regather);  // hysteresis: still above var_min
  cmd = alg2_steered(c, kWs, kB, meas({40, 14, 0}, {2, 2}, 3.0, 3.0), st, h);
  EXPECT_EQ(st.corner, -1);
  EXPECT_NE(cmd.mode, Mode::regather);
}

}  // namespace
}  // namespace gs
