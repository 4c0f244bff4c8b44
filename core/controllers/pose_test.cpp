// SPDX-License-Identifier: MIT
// Alg. 1 and Alg. 2 (controllers/pose.h) step by step, on small hand-built states: one test per
// line (or group of lines) of the printed algorithm, then the whole controller through control().
#include "core/controllers/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/controllers/controller_testing.h"
#include "core/controllers/line.h"
#include "core/controllers/orientation.h"
#include "core/controllers/task.h"
#include "core/controllers/translation.h"

namespace gs {
namespace {

using std::numbers::pi;

using controller_testing::meas;

PoseNaiveDef naive_at(double x, double y, double theta) {
  PoseNaiveDef c;
  c.x_m = x;
  c.y_m = y;
  c.theta_rad = theta;
  return c;
}

// Alg. 2 as printed and extended (variant "extended"; the steered default has pose_steered_test.cpp).
PoseDef alg2_at(double x, double y, double theta) {
  return controller_testing::pose_goal(PoseVariant::extended, x, y, theta);
}

// The extended variant with only the quarter turn (the additions are tested one by one below).
PoseDef turn_only(PoseDef c) {
  c.hold = c.safe_line = c.force_cap = c.stall_retreat = c.clear_corner = false;
  return c;
}

const PoseWorkspace kWs;  // the pose preset's 74.67 x 42 m workspace, 12 m object, 60 Hz

// ---- Alg. 1 ----

TEST(Alg1, Line1GoalFrame) {
  // Goal (40, 22) at 60 deg; the object 3 m along the goal's axis and 2 m across it, its axis
  // 10 deg beyond the goal's.
  const PoseNaiveDef c = naive_at(40, 22, rad(60));
  const Vec2 ex = dir(rad(60)), ey = perp(ex);
  const Vec2 O = Vec2{40, 22} + 3.0 * ex + 2.0 * ey;
  GoalFrame f = alg1_goal_frame(c, {O.x, O.y, rad(70)});
  EXPECT_NEAR(f.x_m, 3.0, 1e-12);
  EXPECT_NEAR(f.y_m, 2.0, 1e-12);
  EXPECT_NEAR(f.theta_rad, rad(10), 1e-12);
  EXPECT_NEAR(f.ex.x, 0.5, 1e-15);
  EXPECT_NEAR(f.ey.x, -std::sqrt(3.0) / 2, 1e-15);
  // The axis has no direction: 60 + 180 - 5 deg is 5 deg short of the goal's axis.
  f = alg1_goal_frame(c, {O.x, O.y, rad(235)});
  EXPECT_NEAR(f.theta_rad, rad(-5), 1e-12);
}

TEST(Alg1, Lines2To12StagesEndWhenTheirLoopConditionFails) {
  // Line 3: turning while |O_theta| > T_theta; then line 6, along x, while |O_x| > T_x.
  EXPECT_EQ(alg1_next_stage(Mode::orient, false, false, false), Mode::orient);
  EXPECT_EQ(alg1_next_stage(Mode::orient, true, false, false), Mode::translate_x);
  // Line 6 ends: line 9, across, while |O_y| > T_y.
  EXPECT_EQ(alg1_next_stage(Mode::translate_x, false, false, false), Mode::translate_x);
  EXPECT_EQ(alg1_next_stage(Mode::translate_x, false, true, false), Mode::translate_y);
  // Line 9 ends: the outer loop of line 2 ends only if every error is within its threshold ...
  EXPECT_EQ(alg1_next_stage(Mode::translate_y, true, true, true), Mode::done);
  // ... else it starts over at line 3, and runs on through the loops whose conditions fail.
  EXPECT_EQ(alg1_next_stage(Mode::translate_y, false, true, true), Mode::orient);
  EXPECT_EQ(alg1_next_stage(Mode::translate_y, true, false, true), Mode::translate_x);
  // Within one step the loops run through as far as their conditions let them.
  EXPECT_EQ(alg1_next_stage(Mode::orient, true, true, false), Mode::translate_y);
  EXPECT_EQ(alg1_next_stage(Mode::orient, true, true, true), Mode::done);
  // Done holds while every error stays within its threshold; any error restarts the cycle.
  EXPECT_EQ(alg1_next_stage(Mode::done, true, true, true), Mode::done);
  EXPECT_EQ(alg1_next_stage(Mode::done, true, true, false), Mode::translate_y);  // back to line 9
  EXPECT_EQ(alg1_next_stage(Mode::done, false, true, true), Mode::orient);
}

TEST(Alg1, Line4OrientsByEq6) {
  PoseNaiveDef c = naive_at(40, 22, 0);
  ControllerState st;
  const Measurement m = meas({30, 25, rad(20)}, {20, 25});
  Command cmd = alg1_naive_pose(c, m, st);
  EXPECT_EQ(cmd.mode, Mode::orient);
  EXPECT_TRUE(st.started);
  EXPECT_NEAR(cmd.target_theta_rad, 0.0, 1e-15);
  const Vec2 g = orientation_goal(m.object, 0.0, 10.0, 4.0);  // K 10 m/rad * 20 deg = 3.5 m < 4 m
  EXPECT_NEAR(cmd.goal_m.x, g.x, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, g.y, 1e-12);
  EXPECT_NEAR(norm(cmd.goal_m - Vec2{30, 25}), 10 * rad(20), 1e-12);
}

TEST(Alg1, Lines7And10PushAlongTheFrameTowardTheGoal) {
  PoseNaiveDef c = naive_at(40, 22, 0);
  c.k_tau_clamp_m = 4.0;
  ControllerState st;
  st.started = true;
  st.mode = Mode::translate_x;
  // x = -10 m: line 7 pushes toward +x; eq. (7) puts the goal on the COM's line along +x,
  // offset across it by K_tau * (2 deg) to hold the angle.
  Measurement m = meas({30, 25, rad(2)}, {20, 25});
  Command cmd = alg1_naive_pose(c, m, st);
  EXPECT_EQ(cmd.mode, Mode::translate_x);
  const Vec2 gx = translation_goal(m.object, 0.0, 7.0, 0.0, 4.0);
  EXPECT_NEAR(cmd.goal_m.x, gx.x, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, gx.y, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, 25 + 7 * rad(2), 1e-12);
  // |x| = 0.5 < 1: line 10 pushes across, toward -y (y = +3 m).
  m.object = {39.5, 25, rad(2)};
  cmd = alg1_naive_pose(c, m, st);
  EXPECT_EQ(cmd.mode, Mode::translate_y);
  const Vec2 gy = translation_goal(m.object, 0.0, 7.0, -pi / 2, 4.0);
  EXPECT_NEAR(cmd.goal_m.x, gy.x, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, 25.0, 1e-12);
}

TEST(Alg1, DoneTurnsTheForceOffAndStopRadiusEndsEarly) {
  PoseNaiveDef c = naive_at(40, 22, 0);
  ControllerState st;
  st.started = true;
  st.mode = Mode::translate_y;
  Command cmd = alg1_naive_pose(c, meas({39.5, 22.5, rad(2)}, {30, 22}), st);
  EXPECT_EQ(cmd.mode, Mode::done);
  EXPECT_FALSE(cmd.force_on);
  EXPECT_EQ(cmd.goal_m.x, 30.0);  // the swarm's own mean: no pull
  // stop_radius_m: force off within it (per axis) whatever the stage.
  c.stop_radius_m = 3.0;
  st = {};
  cmd = alg1_naive_pose(c, meas({42.5, 20, rad(30)}, {30, 22}), st);
  EXPECT_EQ(cmd.mode, Mode::done);
  EXPECT_FALSE(cmd.force_on);
  EXPECT_EQ(st.mode, Mode::orient);  // the stage itself was still turning
}

TEST(Alg1, WalksItsStagesThroughControl) {
  Scenario s;
  s.controller.type = ControllerType::pose_naive;
  s.controller.pose_naive = naive_at(40, 22, 0);  // goal frame = world frame shifted to (40, 22)
  s.controller.hysteresis.enabled = false;
  ControllerState st;
  Measurement m = meas({30, 25, rad(20)}, {20, 25});
  EXPECT_EQ(control(s, m, st).mode, Mode::orient);  // |theta| = 20 deg > 5 deg
  m.object.theta_rad = rad(2);
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::translate_x);  // x = -10: push toward +x
  EXPECT_NEAR(c.goal_m.x, 30.0, 1e-9);
  m.object = {39.5, 25, rad(2)};
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::translate_y);  // y = +3: push toward -y, offset across it
  EXPECT_NEAR(c.goal_m.y, 25.0, 1e-9);
  m.object = {39.5, 22.5, rad(2)};
  EXPECT_EQ(control(s, m, st).mode, Mode::done);
  c = control(s, m, st);
  EXPECT_FALSE(c.force_on);
  EXPECT_EQ(c.u_N.x, 0.0);
}

// ---- Alg. 2 ----

TEST(Alg2, Lines1To3FinalLineThroughTheGoal) {
  const PoseDef c = alg2_at(40, 22, rad(60));
  const Line l = alg2_final_line(c);
  EXPECT_NEAR(l.a, 0.5, 1e-15);
  EXPECT_NEAR(l.b, std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(l.a * 40 + l.b * 22 + l.c, 0.0, 1e-12);  // through G
  // The Fig. 5 line of the original page is the same line for a goal at (41, 22).
  const Line f5 = alg2_final_line(alg2_at(41, 22, rad(60)));
  EXPECT_NEAR(f5.c, -39.55255888325765, 1e-12);
}

TEST(Alg2, Lines7To10AuxiliaryLineThroughPAcrossTheFinalOne) {
  const PoseDef c = alg2_at(40, 22, rad(60));
  const Vec2 P = nearest_point(alg2_final_line(c), {10, 22});  // lines 5-6, eq. (8)
  const Line aux = alg2_auxiliary_line(c, P);
  EXPECT_NEAR(aux.a * P.x + aux.b * P.y + aux.c, 0.0, 1e-12);  // through P
  EXPECT_NEAR(std::atan2(aux.b, aux.a), rad(150), 1e-12);      // normal angle theta_t = goal + 90 deg
  const Line fin = alg2_final_line(c);
  EXPECT_NEAR(aux.a * fin.a + aux.b * fin.b, 0.0, 1e-15);  // the two lines cross at right angles
  // O lies on the auxiliary line (P is O's foot on the final line), so line 11 pushes O along it.
  EXPECT_NEAR(aux.a * 10 + aux.b * 22 + aux.c, 0.0, 1e-9);
}

TEST(Alg2, Line11PushesTowardPWithTheAxisAcrossTheAuxiliaryLine) {
  PoseDef c = alg2_at(40, 22, 0);  // final line x = 40
  c.k_tau_clamp_m = 4.0;
  ControllerState st;
  // O = (30, 25): P = (40, 25), d = 10 m; the auxiliary line is y = 25, the axis target 90 deg
  // (perpendicular to it), reached within 2 deg: no turn in place.
  const Measurement m = meas({30, 25, rad(92)}, {20, 25});
  Command cmd = alg2_printed(c, m, st);
  EXPECT_EQ(cmd.mode, Mode::approach);
  EXPECT_EQ(st.phase, 0);
  EXPECT_NEAR(cmd.target_theta_rad, pi / 2, 1e-12);
  ASSERT_TRUE(cmd.has_line);
  EXPECT_NEAR(cmd.line.a * 0 + cmd.line.b * 25 + cmd.line.c, 0.0, 1e-9);  // y = 25
  EXPECT_EQ(norm(cmd.push_dir), 0.0);  // as printed: no push direction for the regather corner
  const Vec2 g = translation_goal(m.object, pi / 2, 7.0, 0.0, 4.0);  // eq. (7) toward +x
  EXPECT_NEAR(cmd.goal_m.x, g.x, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, g.y, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, 25 + 7 * rad(2), 1e-12);
}

TEST(Alg2, Lines12And13SwitchToTheFinalLineOnceNearForGood) {
  PoseDef c = alg2_at(40, 22, 0);
  c.C_m = 0.9;
  ControllerState st;
  alg2_printed(c, meas({39.2, 25, rad(90)}, {30, 25}), st);  // d = 0.8 < C
  EXPECT_EQ(st.phase, 1);
  // Latched: pushed off the line again, it stays on line 14.
  alg2_printed(c, meas({35, 25, rad(0)}, {30, 25}), st);
  EXPECT_EQ(st.phase, 1);
  st = {};
  alg2_printed(c, meas({39.0, 25, rad(90)}, {30, 25}), st);  // d = 1.0 > C
  EXPECT_EQ(st.phase, 0);
}

TEST(Alg2, Line14FollowsTheFinalLineTowardG) {
  PoseDef c = alg2_at(40, 22, 0);
  ControllerState st;
  st.phase = 1;
  const Measurement m = meas({40, 30, rad(3)}, {40, 36});
  Command cmd = alg2_printed(c, m, st);
  EXPECT_EQ(cmd.mode, Mode::follow);
  EXPECT_NEAR(cmd.target_theta_rad, 0.0, 1e-12);  // the axis along the final line's normal
  const Vec2 g = translation_goal(m.object, 0.0, 7.0, -pi / 2, 0.0);
  EXPECT_NEAR(cmd.goal_m.x, g.x, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, g.y, 1e-12);
  EXPECT_NEAR(cmd.line.a * 40 + cmd.line.c, 0.0, 1e-12);  // the line x = 40
}

TEST(Alg2, TurnsInPlaceWhileTheAxisErrorIsLarge) {
  Scenario s;
  s.controller.type = ControllerType::pose;
  s.controller.pose = turn_only(alg2_at(40, 22, 0));
  s.controller.hysteresis.enabled = false;
  ControllerState st;
  st.phase = 1;  // on the final line x = 40: target axis 0
  // 80 deg off (> 15 deg): eq. (6) from the swarm's side (+x of a vertical-ish axis), clamp 4 m.
  Measurement m = meas({40, 30, rad(80)}, {45, 30});
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::orient);
  const Vec2 e = dir(rad(80));
  EXPECT_NEAR(c.goal_m.x, 40 - 4 * e.x, 1e-9);  // below the COM: turns clockwise from +x
  EXPECT_NEAR(c.goal_m.y, 30 - 4 * e.y, 1e-9);
  m.object.theta_rad = rad(10);  // between exit (5) and enter (15): keeps turning
  EXPECT_EQ(control(s, m, st).mode, Mode::orient);
  m.object.theta_rad = rad(4);  // below 5 deg: back to pushing along the line toward G
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::follow);
  m.object.theta_rad = rad(10);  // below 15 deg: keeps pushing
  EXPECT_EQ(control(s, m, st).mode, Mode::follow);
  // Pushing toward G = (40, 22) from (40, 30): straight down, and the task says so.
  EXPECT_NEAR(c.push_dir.x, 0.0, 1e-12);
  EXPECT_NEAR(c.push_dir.y, -1.0, 1e-12);
}

TEST(Alg2, DoneNeedsPositionAndAngleAndHoldsWithTwiceTheTolerances) {
  PoseDef c = turn_only(alg2_at(40, 22, 0));
  EXPECT_FALSE(alg2_done(c, {40, 22, 0}, false));  // stop_radius_m = 0: never
  c.stop_radius_m = 1.0;
  c.T_theta_rad = rad(5);
  EXPECT_TRUE(alg2_done(c, {40.5, 22.5, rad(4)}, false));
  EXPECT_FALSE(alg2_done(c, {40.5, 22.5, rad(8)}, false));  // in the box, 8 deg off
  EXPECT_FALSE(alg2_done(c, {41.2, 22.0, rad(0)}, false));  // 1.2 m off in x (infinity norm)
  EXPECT_TRUE(alg2_done(c, {40.5, 22.5, rad(8)}, true));    // once done: 10 deg, 2 m
  EXPECT_TRUE(alg2_done(c, {41.8, 20.2, rad(-9)}, true));
  EXPECT_FALSE(alg2_done(c, {40, 22, rad(11)}, true));
  EXPECT_TRUE(alg2_done(c, {40, 22, rad(182)}, false));  // the axis has no direction

  Scenario s;
  s.controller.type = ControllerType::pose;
  s.controller.pose = c;
  s.controller.hysteresis.enabled = false;
  ControllerState st;
  st.phase = 1;
  Measurement m = meas({40.5, 22.5, rad(8)}, {30, 22});
  EXPECT_NE(control(s, m, st).mode, Mode::done);
  m.object.theta_rad = rad(4);
  Command cmd = control(s, m, st);
  EXPECT_EQ(cmd.mode, Mode::done);
  EXPECT_FALSE(cmd.force_on);
  EXPECT_EQ(cmd.u_N.x, 0.0);
  m.object = {41.8, 22.5, rad(8)};  // st.mode is done now: twice the tolerances
  EXPECT_EQ(control(s, m, st).mode, Mode::done);
  m.object.theta_rad = rad(11);
  EXPECT_NE(control(s, m, st).mode, Mode::done);
}

TEST(Alg2, RegatherCornerIsTheOneFarthestBehindThePush) {
  const double W = 74.66666666666667, H = 42.0;
  // Pushing along (cos 60, sin 60) from (10, 22): dot(corner - O, n) is (0,0) -24.05,
  // (W,0) 13.3, (0,H) 12.3, (W,H) 49.7.
  Vec2 k = alg2_regather_corner(W, H, {10, 22}, dir(rad(60)));
  EXPECT_EQ(k.x, 0.0);
  EXPECT_EQ(k.y, 0.0);
  k = alg2_regather_corner(W, H, {70, 40}, dir(rad(240)));  // pushing back the other way
  EXPECT_EQ(k.x, W);
  EXPECT_EQ(k.y, H);
  k = alg2_regather_corner(W, H, {40, 22}, {0.0, -1.0});  // pushing down: a top corner
  EXPECT_EQ(k.y, H);
}

TEST(Alg2, RegathersInTheCornerBehindThePushThroughControl) {
  Scenario s;
  s.workspace.width_m = 74.66666666666667;
  s.workspace.height_m = 42.0;
  s.controller.type = ControllerType::pose;
  s.controller.pose = turn_only(alg2_at(40, 22, rad(60)));
  s.controller.hysteresis.corner_rule = CornerRule::behind;
  ControllerState st;
  // Phase 1 from O = (10, 22): P lies along the final line's normal (cos 60, sin 60), so the
  // push is along it.
  Measurement m = meas({10, 22, rad(150)}, {12, 20}, 20.0, 1.0);  // var_x above 9: regather
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::regather);
  EXPECT_EQ(c.goal_m.x, 0.0);
  EXPECT_EQ(c.goal_m.y, 0.0);
  // Pushing back the other way (object beyond the final line): the far corner (W, H).
  st = {};
  m.object = {70, 40, rad(150)};
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::regather);
  EXPECT_NEAR(c.goal_m.x, 74.66666666666667, 1e-12);
  EXPECT_EQ(c.goal_m.y, 42.0);
}

TEST(Alg2, PrintedNeverTurnsInPlaceAndRegathersAtTheFixedCorner) {
  Scenario s;
  s.controller.type = ControllerType::pose;
  s.controller.pose = alg2_at(40, 22, 0);
  s.controller.pose.variant = PoseVariant::printed;
  s.controller.hysteresis.corner_rule = CornerRule::behind;
  s.controller.hysteresis.corner_x_m = 0.0;
  s.controller.hysteresis.corner_y_m = 21.0;
  ControllerState st;
  st.phase = 1;
  // 80 deg off: the extended variant turns in place (TurnsInPlaceWhileTheAxisErrorIsLarge);
  // as printed, line 14 pushes on with eq. (7), its offset clamped by nothing (k_tau_clamp 0).
  Measurement m = meas({40, 30, rad(80)}, {40, 36});
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::follow);
  const Vec2 g = translation_goal(m.object, 0.0, 7.0, -pi / 2, 0.0);
  EXPECT_NEAR(c.goal_m.x, g.x, 1e-12);
  EXPECT_NEAR(c.goal_m.x, 40 + 7 * rad(80), 1e-9);  // perp of "down" is +x; offset 7 m/rad * 80 deg
  // Spread out: no push direction, so "behind" falls back to the fixed corner.
  m.swarm.var_x_m2 = 20;
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::regather);
  EXPECT_EQ(c.goal_m.x, 0.0);
  EXPECT_EQ(c.goal_m.y, 21.0);
}

TEST(Alg2Additions, SafeLineKeepsPWhereTheCentreClearsTheWalls) {
  PoseDef c = alg2_at(40, 22, 0);  // final line x = 40, from y = 0 to 42
  c.wall_margin_m = 8.0;
  Vec2 P = alg2_safe_point(c, kWs, {40, 3});  // 3 m from the bottom wall: moved up to 8
  EXPECT_NEAR(P.x, 40.0, 1e-12);
  EXPECT_NEAR(P.y, 8.0, 1e-12);
  P = alg2_safe_point(c, kWs, {40, 39});  // near the top: down to 42 - 8
  EXPECT_NEAR(P.y, 34.0, 1e-12);
  P = alg2_safe_point(c, kWs, {40, 20});  // inside: unchanged
  EXPECT_NEAR(P.y, 20.0, 1e-12);
  // A goal nearer a wall than the margin stays reachable: the interval grows to hold it.
  c.y_m = 5.0;
  P = alg2_safe_point(c, kWs, {40, 2});
  EXPECT_NEAR(P.y, 5.0, 1e-12);
  // Through control: phase 0 pushes toward the safe point, not the nearest one.
  PoseDef e = turn_only(alg2_at(40, 22, 0));
  e.safe_line = true;
  ControllerState st;
  const Command cmd = alg2_pose(e, kWs, meas({20, 3, rad(90)}, {10, 3}), st);
  const Vec2 d = Vec2{40, 8} - Vec2{20, 3};
  EXPECT_NEAR(cmd.push_dir.x, d.x / norm(d), 1e-12);
  EXPECT_NEAR(cmd.push_dir.y, d.y / norm(d), 1e-12);
}

TEST(Alg2Additions, ForceCapLimitsTheGoalsDistanceFromTheMean) {
  PoseDef c = turn_only(alg2_at(40, 22, 0));
  EXPECT_NEAR(alg2_cap_m(c, 100.0), 3.0, 1e-12);  // defaults: 0.25 m per m, within [1, 3] m
  EXPECT_NEAR(alg2_cap_m(c, 8.0), 2.0, 1e-12);
  EXPECT_NEAR(alg2_cap_m(c, 1.0), 1.0, 1e-12);
  c.force_cap = true;
  ControllerState st;
  st.phase = 1;
  // On the final line 8 m above G, the mean 10 m above the object: eq. (7)'s goal (the COM) is
  // 10 m away; capped at 2 m toward it.
  const Command cmd = alg2_pose(c, kWs, meas({40, 30, 0.0}, {40, 40}), st);
  EXPECT_EQ(cmd.mode, Mode::follow);
  EXPECT_NEAR(cmd.goal_m.x, 40.0, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, 38.0, 1e-12);
}

TEST(Alg2Additions, StallRetreatBacksOffAfterNoProgressThenComesAgain) {
  PoseDef c = turn_only(alg2_at(40, 22, 0));
  c.stall_retreat = true;
  c.stall_s = 1.0;
  c.stall_clear_m = 14.0;
  ControllerState st;
  st.phase = 1;
  // The mean sits on its goal (the COM) and nothing moves: after 1 s (60 steps) the swarm backs
  // off to the corner behind the push (pushing down from (40, 30): a top corner).
  Measurement m = meas({40, 30, 0.0}, {40, 30});
  Command cmd;
  for (long k = 0; k <= 60; ++k) {
    m.step = k;
    cmd = alg2_pose(c, kWs, m, st);
    ASSERT_EQ(cmd.mode, Mode::follow) << k;
  }
  m.step = 61;
  cmd = alg2_pose(c, kWs, m, st);
  EXPECT_EQ(cmd.mode, Mode::regather);
  EXPECT_TRUE(st.retreating);
  EXPECT_EQ(cmd.goal_m.y, 42.0);
  // Until the mean is 14 m from the object's centre; then it pushes again, with a fresh clock.
  m.step = 62;
  m.swarm.mean_m = {40, 43.9};
  EXPECT_EQ(alg2_pose(c, kWs, m, st).mode, Mode::regather);
  m.step = 63;
  m.swarm.mean_m = {40, 44.1};
  EXPECT_EQ(alg2_pose(c, kWs, m, st).mode, Mode::follow);
  EXPECT_FALSE(st.retreating);
  m.step = 100;
  EXPECT_EQ(alg2_pose(c, kWs, m, st).mode, Mode::follow);  // 37 steps: not yet a stall
  // Progress (0.25 m or more) restarts the clock.
  m.step = 120;
  m.object = {40, 29.5, 0.0};
  EXPECT_EQ(alg2_pose(c, kWs, m, st).mode, Mode::follow);
  m.step = 170;
  EXPECT_EQ(alg2_pose(c, kWs, m, st).mode, Mode::follow);
}

TEST(Alg2Additions, ClearCornerSkipsTheCornerTheObjectIsIn) {
  const double W = 74.66666666666667, H = 42.0;
  // Pushing along (-0.6, -0.8) from (70, 38): dot(corner - O, push) is (W, H) -6.0, (W, 0) 27.6,
  // (0, H) 38.8, (0, 0) 72.4; the farthest behind, (W, H), is 6.1 m from the object.
  const Vec2 push{-0.6, -0.8};
  Vec2 k = alg2_regather_corner(W, H, {70, 38}, push);
  EXPECT_EQ(k.x, W);
  EXPECT_EQ(k.y, H);
  k = alg2_regather_corner(W, H, {70, 38}, push, 14.0);  // the next one behind: (W, 0)
  EXPECT_EQ(k.x, W);
  EXPECT_EQ(k.y, 0.0);
  // Every corner too near (a tiny workspace): the rule falls back to all of them.
  k = alg2_regather_corner(10, 10, {5, 5}, {0.0, -1.0}, 14.0);
  EXPECT_EQ(k.y, 10.0);
}

TEST(Alg2Additions, HoldGathersTheSwarmAwayFromTheObjectOnceDone) {
  PoseDef c = turn_only(alg2_at(40, 22, 0));
  c.stop_radius_m = 1.0;
  c.hold = true;
  c.hold_retreat_m = 8.0;
  ControllerState st;
  st.phase = 1;
  // Done with the mean 3 m to the object's right: the hold point is 8 m farther right.
  Measurement m = meas({40.2, 22.3, rad(2)}, {43, 22.3});
  m.step = 500;
  Command cmd = alg2_pose(c, kWs, m, st);
  EXPECT_EQ(cmd.mode, Mode::done);
  EXPECT_TRUE(cmd.force_on);
  EXPECT_NEAR(cmd.goal_m.x, 51.0, 1e-12);
  EXPECT_NEAR(cmd.goal_m.y, 22.3, 1e-12);
  EXPECT_EQ(st.done_step, 500);
  // The point is kept while the swarm moves; and within 1 m of the walls.
  m.swarm.mean_m = {48, 22};
  cmd = alg2_pose(c, kWs, m, st);
  EXPECT_NEAR(cmd.goal_m.x, 51.0, 1e-12);
  EXPECT_EQ(alg2_hold_point(c, kWs, {70, 22}, {72, 22}).x, kWs.width_m - 1.0);
  // Nudged off beyond twice the tolerances (control() records the mode): the task resumes.
  st.mode = Mode::done;
  m.object = {41.5, 22.3, rad(2)};  // within twice the radius: still done
  EXPECT_EQ(alg2_pose(c, kWs, m, st).mode, Mode::done);
  m.object = {42.5, 22.3, rad(2)};
  cmd = alg2_pose(c, kWs, m, st);
  EXPECT_EQ(cmd.mode, Mode::follow);
  EXPECT_EQ(st.done_step, -1);
  // hold = false: the force goes off instead.
  c.hold = false;
  st = {};
  m.object = {40.2, 22.3, rad(2)};
  cmd = alg2_pose(c, kWs, m, st);
  EXPECT_EQ(cmd.mode, Mode::done);
  EXPECT_FALSE(cmd.force_on);
}

}  // namespace
}  // namespace gs
