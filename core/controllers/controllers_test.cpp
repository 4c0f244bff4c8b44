// SPDX-License-Identifier: MIT
// Each control law against values worked out by hand, including points computed in the original
// simulations' y-down screen frame (x, y_S) and converted to ours, (x, H - y_S), with angles
// negated. The pose algorithms are tested step by step in pose_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/controllers/controller_testing.h"
#include "core/controllers/hysteresis.h"
#include "core/controllers/line.h"
#include "core/controllers/orientation.h"
#include "core/controllers/pd.h"
#include "core/controllers/task.h"
#include "core/controllers/tasks.h"
#include "core/controllers/torque.h"
#include "core/controllers/translation.h"

namespace gs {
namespace {

using std::numbers::pi;

TEST(Pd, Eq4) {
  // u = 12 (goal - mean) - 0.5 v = 12 (6, 2) - 0.5 (2, -1) = (71, 24.5)
  Vec2 u = pd_force({10, 5}, {4, 3}, {2, -1}, 12, 0.5);
  EXPECT_DOUBLE_EQ(u.x, 71.0);
  EXPECT_DOUBLE_EQ(u.y, 24.5);
}

TEST(Hysteresis, EntersAboveMaxLeavesBelowMin) {
  EXPECT_FALSE(next_regather(false, 8.9, 8.9, 9, 2, false));
  EXPECT_TRUE(next_regather(false, 9.1, 1.0, 9, 2, false));
  EXPECT_TRUE(next_regather(false, 1.0, 1.0, 9, 2, true));  // the door's extra trigger
  EXPECT_TRUE(next_regather(true, 1.9, 2.1, 9, 2, false));  // one variance still above the minimum
  EXPECT_FALSE(next_regather(true, 1.9, 1.9, 9, 2, false));
}

TEST(Torque, Eq5FromThePivot) {
  const Vec2 pivot{18.666666666666668, 0.2};
  Vec2 g = torque_goal(pivot, pi / 2, 7.5);  // C = 5/8 of the 12 m door, vertical
  EXPECT_NEAR(g.x, 18.666666666666668, 1e-12);
  EXPECT_NEAR(g.y, 7.7, 1e-12);
  g = torque_goal(pivot, rad(60), 12.0);  // C = L with the door at 60 deg
  EXPECT_NEAR(g.x, pivot.x + 6.0, 1e-12);
  EXPECT_NEAR(g.y, 0.2 + 12 * std::sqrt(3.0) / 2, 1e-12);
}

TEST(Torque, OriginalVariantOfTheFig2Page) {
  // The Fig. 2 door of the original page: COM (18.667, 6.2) once the hinge has pulled it down,
  // vertical; its law puts the goal for C = 5L/8 at (18.791, 7.695) and for C = L at
  // (19.165, 12.179) (by hand: COM + (C L - 6) (cos(90 deg - a), sin(90 deg - a)), a = atan2(0.5, 6)).
  const Vec2 com{18.666666666666668, 6.2};
  Vec2 g = torque_goal_original(com, pi / 2, 12.0, 7.5);
  EXPECT_NEAR(g.x, 18.791, 5e-4);
  EXPECT_NEAR(g.y, 7.695, 5e-4);
  g = torque_goal_original(com, pi / 2, 12.0, 12.0);
  EXPECT_NEAR(g.x, 19.165, 5e-4);
  EXPECT_NEAR(g.y, 12.179, 5e-4);
}

TEST(Orientation, Eq6WithAndWithoutClamp) {
  // O = (10, 14), major axis vertical, target 60 deg: offset = 10 * (pi/6) = 5.236 m up the axis.
  const Pose o{10, 14, pi / 2};
  Vec2 g = orientation_goal(o, rad(60), 10, 0);
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 14 + 10 * pi / 6, 1e-12);
  g = orientation_goal(o, rad(60), 10, 4);  // clamped to 4 m
  EXPECT_NEAR(g.y, 18.0, 1e-12);
  g = orientation_goal(o, rad(120), 10, 4);  // the other way: below the COM
  EXPECT_NEAR(g.y, 10.0, 1e-12);
}

TEST(Orientation, SidedEq6IsEq6FromMinusXAndFlipsFromPlusX) {
  // O = (10, 14), axis vertical, target 60 deg: |offset| = 10 * pi/6 = 5.236 m along the axis.
  const Pose o{10, 14, pi / 2};
  Vec2 g = orientation_goal_sided(o, rad(60), {0, 14}, 10, 0);  // swarm at -x: eq. (6) itself
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 14 + 10 * pi / 6, 1e-12);
  // From +x the push points along -x, so it must land below the COM to turn clockwise:
  // torque = (0, -5.236) x (-1, 0) = -5.236 < 0.
  g = orientation_goal_sided(o, rad(60), {20, 14}, 10, 0);
  EXPECT_NEAR(g.y, 14 - 10 * pi / 6, 1e-12);
  g = orientation_goal_sided(o, rad(60), {20, 14}, 10, 4);  // clamped
  EXPECT_NEAR(g.y, 10.0, 1e-12);
  // The axis has no direction: theta = -90 deg is the same axis, and gives the same goal.
  g = orientation_goal_sided({10, 14, -pi / 2}, rad(60), {0, 14}, 10, 4);
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 18.0, 1e-12);
}

TEST(Orientation, FixedPointLawOfFig3Data) {
  // The bang-bang law of the original Fig. 3 page: with the axis vertical the goal is 4 m from the
  // COM along the long axis, toward the end to be pushed: above for a clockwise target (60 deg),
  // below for 120 deg.
  const Pose o{10, 14, pi / 2};
  Vec2 g = orientation_goal_fixed_point(o, rad(60), 6, 4);
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 18.0, 1e-12);
  g = orientation_goal_fixed_point(o, rad(120), 6, 4);
  EXPECT_NEAR(g.y, 10.0, 1e-12);
  // Rotated to 60 deg with a 120 deg target: O + (-6 cos 60, -4 sin 60).
  g = orientation_goal_fixed_point({0, 0, rad(60)}, rad(120), 6, 4);
  EXPECT_NEAR(g.x, -3.0, 1e-12);
  EXPECT_NEAR(g.y, -4 * std::sqrt(3.0) / 2, 1e-12);
}

TEST(Translation, Eq7StableSign) {
  // The original Fig. 4 page in our frame: g = (O_x, O_y + 7 theta), theta the axis's tilt from
  // vertical, counter-clockwise. Start tilt +30 deg (axis at 120 deg):
  // the goal is 7 * pi/6 = 3.665 m above the COM; pushing +x above the COM turns it clockwise.
  Vec2 g = translation_goal({10, 11, rad(120)}, pi / 2, 7, 0);
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 11 + 7 * pi / 6, 1e-12);
  g = translation_goal({10, 11, rad(120)}, pi / 2, 7, 0, 2.0);  // clamped offset
  EXPECT_NEAR(g.y, 13.0, 1e-12);
  // Pushing toward +y: the offset is across, toward -x.
  g = translation_goal({0, 0, rad(10)}, 0, 7, pi / 2);
  EXPECT_NEAR(g.x, -7 * rad(10), 1e-12);
  EXPECT_NEAR(g.y, 0.0, 1e-12);
  // The axis has no direction: 180 deg away is no error.
  g = translation_goal({0, 0, pi / 2 + pi}, pi / 2, 7, 0);
  EXPECT_NEAR(g.y, 0.0, 1e-9);
}

TEST(Line, Eq8NearestPointOnTheFig5Line) {
  // The Fig. 5 line through (41, 22) with normal angle 60 deg: (0.5, 0.866025, -39.552559); from the
  // object's start (10, 22) its nearest point is P = (17.75, 35.423), 15.5 m away.
  const Line l{0.5, 0.8660254037844386, -39.55255888325765};
  Vec2 p = nearest_point(l, {10, 22});
  EXPECT_NEAR(p.x, 17.75, 1e-3);
  EXPECT_NEAR(p.y, 35.423, 1e-3);
  EXPECT_NEAR(norm(p - Vec2{10, 22}), 15.5, 1e-3);
  EXPECT_NEAR(l.a * p.x + l.b * p.y + l.c, 0.0, 1e-9);
  // Scaling (a, b, c) by -2 describes the same line.
  Vec2 q = nearest_point({-1.0, -1.7320508075688772, 79.1051177665153}, {10, 22});
  EXPECT_NEAR(q.x, p.x, 1e-9);
  EXPECT_NEAR(q.y, p.y, 1e-9);
  EXPECT_NEAR(deg(perpendicular_angle(l, rad(120))), 60.0, 1e-9);
  EXPECT_NEAR(deg(perpendicular_angle(l, rad(250))), 240.0, 1e-9);
}

TEST(Line, Eq9AsPrinted) {
  // O = (10, 22), P = (17.75, 35.4234), axis 90 deg, target 60 deg (dtheta = -pi/6):
  // g = O + 0.3 (O - P) + 10 sgn(O - P) dtheta = (10 - 2.325 + 5.236, 22 - 4.027 + 5.236).
  const Line l{0.5, 0.8660254037844386, -39.55255888325765};
  const Vec2 P = nearest_point(l, {10, 22});
  Vec2 g = line_goal_paper({10, 22, pi / 2}, l, rad(60), 0.3, 10);
  EXPECT_NEAR(g.x, 10 + 0.3 * (10 - P.x) + 10 * pi / 6, 1e-9);
  EXPECT_NEAR(g.y, 22 + 0.3 * (22 - P.y) + 10 * pi / 6, 1e-9);
  EXPECT_NEAR(g.x, 12.911, 1e-3);
  EXPECT_NEAR(g.y, 23.209, 1e-3);
}

TEST(Line, OriginalLawMatchesTheScreenFrameForm) {
  // Fig. 5's first frame, computed by hand in the original's screen frame (y down, H = 42 m):
  // O_S = (10, 20), P_S = (17.75, 6.577), theta_S = 0, target -30 deg -> Delta = -pi/6, s = -1;
  // test 0.3 (10 - 17.75) + 10 Delta = -7.56 < 6.667; g_S = (10, 20 - (-1 * 0.3 * 13.423 + 10 Delta))
  // = (10, 29.263), i.e. U (10, 42 - 29.263) = (10, 12.737).
  const Line l{0.5, 0.8660254037844386, -39.55255888325765};
  Vec2 g = line_goal_original({10, 22, pi / 2}, l, rad(120), 0.3, 10, 6.666666666666667);
  EXPECT_NEAR(g.x, 10.0, 1e-9);
  EXPECT_NEAR(g.y, 12.737, 1e-3);
  // Far past the line (x test fails): the clamped branch, O - s 6.667 e.
  // O = (70, 22) is 14.5 m past the line: 0.3 * 7.25 + 10 * pi/6 = 7.41 > 6.667.
  g = line_goal_original({70, 22, pi / 2}, l, rad(60), 0.3, 10, 6.666666666666667);
  EXPECT_NEAR(g.x, 70.0, 1e-9);
  EXPECT_NEAR(g.y, 22 + 6.666666666666667, 1e-9);
}

// The task state machines, driven by hand-built measurements.
using controller_testing::meas;

TEST(Task, DoorRegathersWhenTheMeanReachesItsGoal) {
  Scenario s;  // defaults: the door task, C = 5/8, hysteresis 9 / 2, reach trigger 0.5 m
  ControllerState st;
  Measurement m = meas({18.67, 6.2, pi / 2}, {10, 10});
  m.pivot_m = {18.666666666666668, 0.2};
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::push);
  EXPECT_NEAR(c.goal_m.y, 7.7, 1e-9);
  EXPECT_NEAR(c.u_N.x, 12 * (18.666666666666668 - 10), 1e-9);
  m.swarm.mean_m = {18.5, 7.5};  // within 0.5 m of the goal: the swarm flowed past the door
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::regather);
  EXPECT_DOUBLE_EQ(c.goal_m.x, 0.0);
  EXPECT_DOUBLE_EQ(c.goal_m.y, 21.0);
  m.swarm.mean_m = {1, 20};
  c = control(s, m, st);  // variances 1 < 2: leave
  EXPECT_EQ(c.mode, Mode::push);
}

TEST(Task, OrientationScheduleLatchAndPark) {
  Scenario s;
  s.controller.type = ControllerType::orientation;
  s.controller.orientation.targets_rad = {rad(60), rad(120)};
  s.controller.orientation.target_every_steps = 100;
  s.controller.orientation.park_when_reached = true;
  s.controller.hysteresis.enabled = false;
  ControllerState st;
  Measurement m = meas({10, 14, pi / 2}, {2, 11});
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::orient);
  EXPECT_NEAR(c.target_theta_rad, rad(60), 1e-12);
  m.object.theta_rad = rad(60.2);  // within 0.5 deg: reached, park at (2, 19)
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::park);
  EXPECT_DOUBLE_EQ(c.goal_m.y, 19.0);
  m.object.theta_rad = rad(65);  // latched until the next target
  EXPECT_EQ(control(s, m, st).mode, Mode::park);
  m.step = 100;  // next target, 120 deg
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::orient);
  EXPECT_NEAR(c.target_theta_rad, rad(120), 1e-12);
}

TEST(Task, MeanAndTorqueTasksReadTheirOwnTables) {
  MeanDef mean;
  mean.goal_x_m = 1.2;
  mean.goal_y_m = 0.9;
  Command c = mean_task(mean);
  EXPECT_EQ(c.mode, Mode::mean);
  EXPECT_EQ(c.goal_m.x, 1.2);
  EXPECT_EQ(c.goal_m.y, 0.9);
  EXPECT_FALSE(std::isfinite(c.target_theta_rad));

  Measurement m = meas({18.666666666666668, 6.2, pi / 2}, {4, 18});
  m.pivot_m = {18.666666666666668, 0.2};
  TorqueDef tq;  // C = 5/8 of the 12 m door, eq. (5) from the pivot
  c = torque_task(tq, 12.0, m);
  EXPECT_EQ(c.mode, Mode::push);
  EXPECT_NEAR(c.goal_m.y, 0.2 + 7.5, 1e-12);
  tq.law = TorqueLaw::original;  // from the COM, 1.5 m beyond it, ahead of the door's face
  c = torque_task(tq, 12.0, m);
  EXPECT_NEAR(c.goal_m.x, 18.791, 5e-4);
  EXPECT_NEAR(c.goal_m.y, 7.695, 5e-4);
}

TEST(Task, OrientationFixedPointLawAndSchedule) {
  OrientationDef o;
  o.law = OrientationLaw::fixed_point;
  o.targets_rad = {rad(60), rad(120), pi / 2};
  o.target_every_steps = 10;
  ControllerState st;
  Measurement m = meas({10, 14, pi / 2}, {2, 11});
  m.step = 25;  // the third slot: 90 deg, where the fixed-point law's sign is 0
  Command c = orientation_task(o, m, st);
  EXPECT_EQ(st.target_index, 2u);
  EXPECT_EQ(c.target_theta_rad, pi / 2);
  EXPECT_NEAR(c.goal_m.x, 10.0, 1e-12);
  EXPECT_NEAR(c.goal_m.y, 14.0, 1e-12);
  m.step = 31;  // slot 3 mod 3 = the first again: 60 deg, goal 4 m up the axis
  c = orientation_task(o, m, st);
  EXPECT_EQ(st.target_index, 0u);
  EXPECT_NEAR(c.goal_m.y, 18.0, 1e-12);
  EXPECT_EQ(c.mode, Mode::orient);
}

TEST(Task, TranslationTaskIsEq7AlongItsPushDirection) {
  TranslationDef t;  // K_tau 7, goal 90 deg, push toward +x
  Command c = translation_task(t, meas({10, 11, rad(120)}, {3, 11}));
  EXPECT_EQ(c.mode, Mode::translate);
  EXPECT_NEAR(c.goal_m.x, 10.0, 1e-12);
  EXPECT_NEAR(c.goal_m.y, 11 + 7 * pi / 6, 1e-12);
  EXPECT_NEAR(c.target_theta_rad, pi / 2, 1e-15);
  t.k_tau_clamp_m = 2.0;
  EXPECT_NEAR(translation_task(t, meas({10, 11, rad(120)}, {3, 11})).goal_m.y, 13.0, 1e-12);
}

TEST(Task, LineOriginalLawApproachesFirstThenFollowsForGood) {
  LineDef l;  // the Fig. 5 line through (41, 22), normal angle 60 deg
  l.law = LineLaw::original;
  ControllerState st;
  // 15.5 m from the line: approach at 120 deg.
  Command c = line_task(l, meas({10, 22, pi / 2}, {2, 24}), st);
  EXPECT_EQ(c.mode, Mode::approach);
  EXPECT_NEAR(c.target_theta_rad, rad(120), 1e-12);
  EXPECT_NEAR(c.goal_m.y, 12.737, 1e-3);  // the first frame of Fig. 5 (OriginalLawMatchesTheScreenFrameForm)
  ASSERT_TRUE(c.has_line);
  EXPECT_EQ(c.line.c, l.c);
  // Within 2.5 m of P (infinity norm): follow, with the axis along the line's normal (60 deg).
  const Vec2 P = nearest_point({l.a, l.b, l.c}, {30, 25});
  c = line_task(l, meas({P.x - 2, P.y + 2, pi / 2}, {25, 25}), st);
  EXPECT_EQ(c.mode, Mode::follow);
  EXPECT_EQ(st.phase, 1);
  EXPECT_NEAR(c.target_theta_rad, rad(60), 1e-12);
  // Latched: far from the line again, it keeps following.
  EXPECT_EQ(line_task(l, meas({10, 22, pi / 2}, {2, 24}), st).mode, Mode::follow);
  // Eq. (9) as printed has a single phase.
  ControllerState fresh;
  l.law = LineLaw::paper;
  c = line_task(l, meas({10, 22, pi / 2}, {2, 24}), fresh);
  EXPECT_EQ(c.mode, Mode::follow);
  EXPECT_NEAR(c.goal_m.x, 12.911, 1e-3);  // Eq9AsPrinted's goal
}

TEST(Task, ByTargetCornerFollowsTheTargetAngle) {
  Scenario s;
  s.controller.type = ControllerType::orientation;
  s.controller.orientation.targets_rad = {rad(120)};
  s.controller.hysteresis.corner_rule = CornerRule::by_target;
  s.controller.hysteresis.corner_y_m = 21.0;
  s.controller.hysteresis.corner_alt_x_m = 0.5;
  s.controller.hysteresis.corner_alt_y_m = 0.25;
  ControllerState st;
  Command c = control(s, meas({10, 14, pi / 2}, {2, 11}, 12.0, 1.0), st);  // var_x 12 > 9
  EXPECT_EQ(c.mode, Mode::regather);
  EXPECT_EQ(c.goal_m.x, 0.5);  // 120 deg >= 90 deg: the alt corner
  EXPECT_EQ(c.goal_m.y, 0.25);
  s.controller.orientation.targets_rad = {rad(60)};
  c = control(s, meas({10, 14, pi / 2}, {2, 11}, 12.0, 1.0), st);
  EXPECT_EQ(c.goal_m.y, 21.0);
  // "behind" without a push direction (every task but Alg. 2) falls back to the fixed corner.
  s.controller.hysteresis.corner_rule = CornerRule::behind;
  c = control(s, meas({10, 14, pi / 2}, {2, 11}, 12.0, 1.0), st);
  EXPECT_EQ(c.goal_m.x, 0.0);
  EXPECT_EQ(c.goal_m.y, 21.0);
}

}  // namespace
}  // namespace gs
