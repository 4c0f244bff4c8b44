// SPDX-License-Identifier: MIT
// Pose control, the paper's §IV.e: Alg. 1 (naive, pushes along the goal's axes) and Alg. 2
// (pushes perpendicular to the long axis, by line following). Each is one function that takes
// the settings of its table and the step's Measurement and returns the goal of the swarm mean,
// with its memory in ControllerState; the pieces each uses are declared beside it, with the
// algorithm's line numbers, so that every step can be tested on its own.
//
// Alg. 1 (PerpendicularPushesPoseControl), as printed:
//   1: define the frame in which [goal_x, goal_y, goal_theta] = [0, 0, 0]
//   2: while |O_x| > T_x or |O_y| > T_y or |O_theta| > T_theta:
//   3-5:  while |O_theta| > T_theta: orientation control (eq. 6)
//   6-8:  while |O_x| > T_x: straight translation (eq. 7) along the line y = 0
//   9-11: while |O_y| > T_y: straight translation (eq. 7) along the line x = 0
//  12: end
// The nested loops become stages (Mode::orient, translate_x, translate_y, done), one per inner
// loop, advanced on each step until a loop condition holds (alg1_next_stage).
//
// Alg. 2 (PoseControl), as printed, with C < 1:
//   1-3:  the final line a x + b y + c = 0 with (a, b) = (cos goal_theta, sin goal_theta) through G
//   4:    repeat
//   5-6:    P = the point of the final line nearest to O (eq. 8)
//   7-10:   the auxiliary line through P with normal angle theta_t = goal_theta + pi/2
//   11:     line following with perpendicular orientation on the auxiliary line (§IV.d)
//   12-13:  d = |P - O|, until d < C
//   14:   line following with perpendicular orientation on the final line (§IV.d)
// Both phases push perpendicular to the long axis, the purpose the paper gives Alg. 2. Each push
// is eq. (7) with its direction toward the phase's point (toward P, then along the line toward
// G), since eq. (9) as printed does not bring the object to the line (see line.h). The paper
// gives no end test; ours is alg2_done.
//
// That much is alg2_printed (variant "printed"): the paper's phases, lines and switch, nothing
// added. alg2_pose (variant "extended", the default before the steered variant of
// pose_steered.h, which is the default now) adds, each switchable in PoseDef and measured against
// the benchmark's goals (BENCHMARKS.md):
//   quarter turn   Eq. (7) holds the axis only near its target, and each phase starts with a
//                  quarter turn, so while the axis error exceeds orient_enter_rad the object is
//                  first turned in place by eq. (6), from the side the swarm is on, until the
//                  error is below orient_exit_rad (a hysteresis, so the two laws do not chatter).
//   behind corner  While the swarm regathers (the paper's hysteresis-based variance control), it
//                  does so in the corner behind the push (alg2_regather_corner, with
//                  controller.hysteresis.corner_rule = "behind"), so that it meets the object
//                  from the side it must push from; printed states no push direction.
//   clear corner   never the corner the object itself is in (the swarm is trapped there).
//   safe line      P kept where the object's centre clears the walls (alg2_safe_point).
//   force cap      |goal - mean| limited (alg2_cap_m), against overshoot and excursions.
//   stall retreat  no progress for stall_s: the swarm backs off to the regather corner and comes
//                  again (a swarm wrapped around the object's end can hold its mean on its goal).
//   hold           once done, the swarm gathers away from the object (alg2_hold_point) instead of
//                  resting against it, so that it does not nudge the object off the goal.
#pragma once

#include "core/controllers/command.h"
#include "core/scenario.h"

namespace gs {

// ---- Alg. 1 ----

/// Line 1: the object's pose in the goal frame (x along the goal's major axis, y across it) and
/// its axis error wrapped to (-pi/2, pi/2] (a major axis has no direction).
struct GoalFrame {
  Vec2 ex, ey;             ///< the frame's axes in the world
  double x_m = 0.0;        ///< O_x in the frame
  double y_m = 0.0;        ///< O_y
  double theta_rad = 0.0;  ///< O_theta in the frame
};
GoalFrame alg1_goal_frame(const PoseNaiveDef& c, Pose object);

/// Lines 2-12: the stage after `stage` given which errors are within their thresholds. A stage
/// ends when its loop condition fails (orient -> translate_x -> translate_y); after
/// translate_y the outer loop ends (done) if every error is within its threshold, else it
/// starts over (orient); done starts over when any error leaves its threshold. Evaluated until
/// it stops changing (at most one cycle), as the while-loops would be within one step.
Mode alg1_next_stage(Mode stage, bool theta_ok, bool x_ok, bool y_ok);

/// Alg. 1, one step. The stage is st.mode (st.started: the first call begins with orient).
/// orient: eq. (6) to the goal angle; translate_x / translate_y: eq. (7) pushing along the
/// frame's x / y axis toward the goal; done: force off. With stop_radius_m > 0 the force is also
/// off (done) while the COM is within stop_radius_m (per axis) of the goal.
Command alg1_naive_pose(const PoseNaiveDef& c, const Measurement& m, ControllerState& st);

// ---- Alg. 2 ----

/// Lines 1-3: the final line through the goal G with normal angle goal_theta.
Line alg2_final_line(const PoseDef& c);
/// Lines 7-10: the auxiliary line through P with normal angle goal_theta + pi/2.
Line alg2_auxiliary_line(const PoseDef& c, Vec2 P_m);

/// The end test (ours; the paper has none): the COM within stop_radius_m of the goal (infinity
/// norm, as the original's per-axis box) and the axis within T_theta_rad of the goal angle.
/// Once done (`was_done`), both tolerances are doubled, so that the robots settling after the
/// force goes off, which nudge the object, do not restart the task. Never with stop_radius_m = 0.
bool alg2_done(const PoseDef& c, Pose object, bool was_done);

/// Variance control's corner for Alg. 2: of the workspace's four corners ([0, W] x [0, H]), the
/// one farthest behind the push (the smallest dot(corner - O, push_dir)). clear_m > 0 (clear
/// corner): corners within clear_m of O are not used, unless all are.
Vec2 alg2_regather_corner(double width_m, double height_m, Vec2 object_m, Vec2 push_dir, double clear_m = 0.0);

/// The workspace as Alg. 2's additions need it: its size and the object's half-length.
struct PoseWorkspace {
  double width_m = 74.66666666666667, height_m = 42.0;
  double half_length_m = 6.0;
  double dt_s = 1.0 / 60.0;
};

/// Safe line: P moved along the final line into the part of it whose points are at least
/// c.wall_margin_m from every wall; the goal itself is always kept (if it is nearer a wall, the
/// interval is widened to hold it).
Vec2 alg2_safe_point(const PoseDef& c, const PoseWorkspace& w, Vec2 P_m);

/// Force cap: the largest |goal - mean| (m) with distance_left_m to go:
/// clamp(cap_gain * distance_left_m, cap_min_m, cap_max_m).
double alg2_cap_m(const PoseDef& c, double distance_left_m);

/// Hold: where the swarm gathers once done: hold_retreat_m beyond its mean, away from the object's
/// centre, kept 1 m inside the workspace.
Vec2 alg2_hold_point(const PoseDef& c, const PoseWorkspace& w, Vec2 object_m, Vec2 swarm_mean_m);

/// Alg. 2 as printed (variant "printed"), one step. st.phase: 0 = lines 4-13 (mode approach),
/// 1 = line 14 (mode follow); Mode::done (force off) by alg2_done. Sets the line followed and the
/// target axis angle; no push direction.
Command alg2_printed(const PoseDef& c, const Measurement& m, ControllerState& st);

/// Alg. 2 with its additions (variant "extended"), one step: the phases of alg2_printed, with
/// st.orienting (mode orient) for the quarter turn, st.retreating (mode regather) for the stall
/// retreat, and Mode::done while holding. Sets push_dir (for alg2_regather_corner).
Command alg2_pose(const PoseDef& c, const PoseWorkspace& w, const Measurement& m, ControllerState& st);

}  // namespace gs
