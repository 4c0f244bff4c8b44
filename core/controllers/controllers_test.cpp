// SPDX-License-Identifier: MIT
// Each control law against values worked out by hand, including the reference's worked examples
// (original-simulations.md §1.5, §1.6, §4.4) converted to the y-up frame.
#include <gtest/gtest.h>

#include <cmath>

#include "core/controllers/hysteresis.h"
#include "core/controllers/line.h"
#include "core/controllers/orientation.h"
#include "core/controllers/pd.h"
#include "core/controllers/task.h"
#include "core/controllers/torque.h"
#include "core/controllers/translation.h"

namespace gs {
namespace {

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
  Vec2 g = torque_goal(pivot, kPi / 2, 7.5);  // C = 5/8 of the 12 m door, vertical
  EXPECT_NEAR(g.x, 18.666666666666668, 1e-12);
  EXPECT_NEAR(g.y, 7.7, 1e-12);
  g = torque_goal(pivot, rad(60), 12.0);  // C = L with the door at 60 deg
  EXPECT_NEAR(g.x, pivot.x + 6.0, 1e-12);
  EXPECT_NEAR(g.y, 0.2 + 12 * std::sqrt(3.0) / 2, 1e-12);
}

TEST(Torque, OriginalVariantMatchesWorkedExampleA) {
  // Reference §1.5: door COM U (18.667, 6.2), vertical; C = 5L/8 -> goal U (18.791, 7.695);
  // C = L -> (19.165, 12.179).
  const Vec2 com{18.666666666666668, 6.2};
  Vec2 g = torque_goal_original(com, kPi / 2, 12.0, 7.5);
  EXPECT_NEAR(g.x, 18.791, 5e-4);
  EXPECT_NEAR(g.y, 7.695, 5e-4);
  g = torque_goal_original(com, kPi / 2, 12.0, 12.0);
  EXPECT_NEAR(g.x, 19.165, 5e-4);
  EXPECT_NEAR(g.y, 12.179, 5e-4);
}

TEST(Orientation, Eq6WithAndWithoutClamp) {
  // O = (10, 14), major axis vertical, target 60 deg: offset = 10 * (pi/6) = 5.236 m up the axis.
  const Pose o{10, 14, kPi / 2};
  Vec2 g = orientation_goal(o, rad(60), 10, 0);
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 14 + 10 * kPi / 6, 1e-12);
  g = orientation_goal(o, rad(60), 10, 4);  // clamped to 4 m
  EXPECT_NEAR(g.y, 18.0, 1e-12);
  g = orientation_goal(o, rad(120), 10, 4);  // the other way: below the COM
  EXPECT_NEAR(g.y, 10.0, 1e-12);
}

TEST(Orientation, SidedEq6IsEq6FromMinusXAndFlipsFromPlusX) {
  // O = (10, 14), axis vertical, target 60 deg: |offset| = 10 * pi/6 = 5.236 m along the axis.
  const Pose o{10, 14, kPi / 2};
  Vec2 g = orientation_goal_sided(o, rad(60), {0, 14}, 10, 0);  // swarm at -x: eq. (6) itself
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 14 + 10 * kPi / 6, 1e-12);
  // From +x the push points along -x, so it must land below the COM to turn clockwise:
  // torque = (0, -5.236) x (-1, 0) = -5.236 < 0.
  g = orientation_goal_sided(o, rad(60), {20, 14}, 10, 0);
  EXPECT_NEAR(g.y, 14 - 10 * kPi / 6, 1e-12);
  g = orientation_goal_sided(o, rad(60), {20, 14}, 10, 4);  // clamped
  EXPECT_NEAR(g.y, 10.0, 1e-12);
  // The axis has no direction: theta = -90 deg is the same axis, and gives the same goal.
  g = orientation_goal_sided({10, 14, -kPi / 2}, rad(60), {0, 14}, 10, 4);
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 18.0, 1e-12);
}

TEST(Orientation, FixedPointLawOfFig3Data) {
  // Reference §4.2: at theta_U = 0 (vertical) the goal is 4 m from the COM along the long axis,
  // toward the end to be pushed: above for a clockwise target (60 deg), below for 120 deg.
  const Pose o{10, 14, kPi / 2};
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
  // Reference §4.3 in U: g = (O_x, O_y + 7 theta_U). Start theta_U = +30 deg (axis at 120 deg):
  // the goal is 7 * pi/6 = 3.665 m above the COM; pushing +x above the COM turns it clockwise.
  Vec2 g = translation_goal({10, 11, rad(120)}, kPi / 2, 7, 0);
  EXPECT_NEAR(g.x, 10.0, 1e-12);
  EXPECT_NEAR(g.y, 11 + 7 * kPi / 6, 1e-12);
  g = translation_goal({10, 11, rad(120)}, kPi / 2, 7, 0, 2.0);  // clamped offset
  EXPECT_NEAR(g.y, 13.0, 1e-12);
  // Pushing toward +y: the offset is across, toward -x.
  g = translation_goal({0, 0, rad(10)}, 0, 7, kPi / 2);
  EXPECT_NEAR(g.x, -7 * rad(10), 1e-12);
  EXPECT_NEAR(g.y, 0.0, 1e-12);
  // The axis has no direction: 180 deg away is no error.
  g = translation_goal({0, 0, kPi / 2 + kPi}, kPi / 2, 7, 0);
  EXPECT_NEAR(g.y, 0.0, 1e-9);
}

TEST(Line, Eq8NearestPointOfWorkedExampleB) {
  // Reference §1.6: line U (0.5, 0.866025, -39.552559); object (10, 22); P = (17.75, 35.423), 15.5 m.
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
  Vec2 g = line_goal_paper({10, 22, kPi / 2}, l, rad(60), 0.3, 10);
  EXPECT_NEAR(g.x, 10 + 0.3 * (10 - P.x) + 10 * kPi / 6, 1e-9);
  EXPECT_NEAR(g.y, 22 + 0.3 * (22 - P.y) + 10 * kPi / 6, 1e-9);
  EXPECT_NEAR(g.x, 12.911, 1e-3);
  EXPECT_NEAR(g.y, 23.209, 1e-3);
}

TEST(Line, OriginalLawMatchesTheScreenFrameForm) {
  // Fig. 5's first frame, computed by hand in the original's screen frame (reference §4.4):
  // O_S = (10, 20), P_S = (17.75, 6.577), theta_S = 0, target -30 deg -> Delta = -pi/6, s = -1;
  // test 0.3 (10 - 17.75) + 10 Delta = -7.56 < 6.667; g_S = (10, 20 - (-1 * 0.3 * 13.423 + 10 Delta))
  // = (10, 29.263), i.e. U (10, 42 - 29.263) = (10, 12.737).
  const Line l{0.5, 0.8660254037844386, -39.55255888325765};
  Vec2 g = line_goal_original({10, 22, kPi / 2}, l, rad(120), 0.3, 10, 6.666666666666667);
  EXPECT_NEAR(g.x, 10.0, 1e-9);
  EXPECT_NEAR(g.y, 12.737, 1e-3);
  // Far past the line (x test fails): the clamped branch, O - s 6.667 e.
  // O = (70, 22) is 14.5 m past the line: 0.3 * 7.25 + 10 * pi/6 = 7.41 > 6.667.
  g = line_goal_original({70, 22, kPi / 2}, l, rad(60), 0.3, 10, 6.666666666666667);
  EXPECT_NEAR(g.x, 70.0, 1e-9);
  EXPECT_NEAR(g.y, 22 + 6.666666666666667, 1e-9);
}

// The task state machines, driven by hand-built measurements.
Measurement meas(Pose object, Vec2 mean, double vx = 1.0, double vy = 1.0) {
  Measurement m;
  m.has_object = true;
  m.object = object;
  m.swarm.mean_m = mean;
  m.swarm.var_x_m2 = vx;
  m.swarm.var_y_m2 = vy;
  return m;
}

TEST(Task, DoorRegathersWhenTheMeanReachesItsGoal) {
  Scenario s;  // defaults: the door task, C = 5/8, hysteresis 9 / 2, reach trigger 0.5 m
  ControllerState st;
  Measurement m = meas({18.67, 6.2, kPi / 2}, {10, 10});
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
  s.controller.targets_rad = {rad(60), rad(120)};
  s.controller.target_every_steps = 100;
  s.controller.park_when_reached = true;
  s.controller.hysteresis.enabled = false;
  ControllerState st;
  Measurement m = meas({10, 14, kPi / 2}, {2, 11});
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

TEST(Task, NaiveAlg1WalksItsStages) {
  Scenario s;
  s.controller.type = ControllerType::pose_naive;
  s.controller.pose_x_m = 40;
  s.controller.pose_y_m = 22;
  s.controller.pose_theta_rad = 0;  // goal frame = world frame shifted to (40, 22)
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
  EXPECT_FALSE(control(s, m, st).force_on);
}

TEST(Task, Alg2SwitchesToTheFinalLineWhenNear) {
  Scenario s;
  s.controller.type = ControllerType::pose;
  s.controller.pose_x_m = 40;
  s.controller.pose_y_m = 22;
  s.controller.pose_theta_rad = 0;  // final line x = 40
  s.controller.alg2_C_m = 0.9;
  s.controller.hysteresis.enabled = false;
  ControllerState st;
  Measurement m = meas({30, 25, kPi / 2}, {20, 25});
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::approach);
  EXPECT_NEAR(c.target_theta_rad, kPi / 2, 1e-12);  // long axis parallel to the final line
  ASSERT_TRUE(c.has_line);
  EXPECT_NEAR(c.line.a * 30 + c.line.b * 25 + c.line.c, 0.0, 1e-9);  // the auxiliary line passes through O
  m.object = {39.5, 25, rad(3)};                                     // d = 0.5 < C, axis within 5 deg of the new target
  c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::follow);
  EXPECT_NEAR(c.target_theta_rad, 0.0, 1e-9);  // perpendicular to x = 40 (nearest representative)
}

TEST(Task, Alg2TurnsInPlaceWhileTheAxisErrorIsLarge) {
  Scenario s;
  s.controller.type = ControllerType::pose;
  s.controller.pose_x_m = 40;
  s.controller.pose_y_m = 22;
  s.controller.pose_theta_rad = 0;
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

TEST(Task, Alg2IsDoneOnlyWithTheAxisNearTheGoalAngle) {
  Scenario s;
  s.controller.type = ControllerType::pose;
  s.controller.pose_x_m = 40;
  s.controller.pose_y_m = 22;
  s.controller.pose_theta_rad = 0;
  s.controller.stop_radius_m = 1.0;
  s.controller.T_theta_rad = rad(5);
  s.controller.hysteresis.enabled = false;
  ControllerState st;
  st.phase = 1;
  Measurement m = meas({40.5, 22.5, rad(8)}, {30, 22});
  EXPECT_NE(control(s, m, st).mode, Mode::done);  // in the box, but 8 deg off
  m.object.theta_rad = rad(4);
  Command c = control(s, m, st);
  EXPECT_EQ(c.mode, Mode::done);
  EXPECT_FALSE(c.force_on);
  EXPECT_EQ(c.u_N.x, 0.0);
  // Once done, it holds within twice the tolerances (8 deg, 1.8 m) and lets go beyond them.
  m.object = {41.8, 22.5, rad(8)};
  EXPECT_EQ(control(s, m, st).mode, Mode::done);
  m.object.theta_rad = rad(11);
  EXPECT_NE(control(s, m, st).mode, Mode::done);
}

TEST(Task, RegathersInTheCornerBehindThePush) {
  Scenario s;
  s.workspace.width_m = 74.66666666666667;
  s.workspace.height_m = 42.0;
  s.controller.type = ControllerType::pose;
  s.controller.pose_x_m = 40;
  s.controller.pose_y_m = 22;
  s.controller.pose_theta_rad = rad(60);
  s.controller.hysteresis.corner_rule = CornerRule::behind;
  ControllerState st;
  // Phase 1 from O = (10, 22): P lies along the final line's normal (cos 60, sin 60), so the
  // push is along it; dot(corner - O, n): (0,0) -24.05, (W,0) 13.3, (0,H) 12.3, (W,H) 49.7.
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

}  // namespace
}  // namespace gs
