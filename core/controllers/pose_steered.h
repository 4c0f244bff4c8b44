// SPDX-License-Identifier: MIT
// Alg. 2 (§IV.e) steered by its push point: variant "steered" of [controller.pose], the default.
//
// Why it exists. Alg. 2 pushes the object perpendicular to its long axis, first to a point P of
// the final line (the auxiliary line, lines 4-13), then along the final line to the goal G (line
// 14). With a frictionless robot-object contact (the preset's: robot friction 5 x object friction
// 0), a swarm pressed on a broad face moves the object only along that face's normal, and the
// offset of its push point along the face turns it: the object is steered like a car whose
// heading is the push direction. Eq. (7) holds the axis at a fixed angle and so cannot bring a
// laterally displaced object onto the line, nor turn it a quarter turn at P; the extended
// variant's turn in place moves it off the line again. Here both phases follow their line by
// pure pursuit, the classic path-following law for a car:
//   heading error    e = angle from the push direction d to (carrot - O), the carrot being the
//                    point lookahead_m ahead of the object's projection on the line;
//   push point       s = -k_steer e, clamped, along perp(d) (a push at +s perp(d) turns the object
//                    clockwise: torque = -s F), i.e. eq. (7) with the heading error in place of
//                    the axis error.
// The phases, the auxiliary line and the switch are the paper's; what is added, each measured
// on the benchmark's goals (BENCHMARKS.md):
//   run-up       P is moved back along the final line so that phase 2 has runup_m to converge,
//                and kept wall_margin_m from the walls (pose_steered_final_line);
//   faces        the pushed face is the broad face whose normal points toward the carrot; when it
//                changes, the swarm goes around the object to a staging point behind it, on a
//                shortest route that keeps clearance_m from the object (mode reposition);
//   force cap    |goal - mean| <= push_cap_m, and near G in proportion to the distance left, so
//                that the object stops on G (its damping stops it within 0.1 s);
//   hold         once within done_m and done_rad, the swarm backs away from the face and gathers
//                there until the object leaves resume_m or resume_rad; overshooting G restarts
//                the approach from the far side of G.
#pragma once

#include "core/controllers/command.h"
#include "core/controllers/pose.h"
#include "core/scenario.h"

namespace gs {

/// The final line as the steered variant travels it: the point G - t u is reached at t = 0, the
/// line's direction of travel u is +-perp(goal axis) (line_sign), and the run-up point P is where
/// the object joins it.
struct SteerLine {
  Vec2 G, u;         ///< goal and unit direction of travel
  double t_max = 0;  ///< the farthest t at which the object at G - t u, and the swarm behind it, clear the walls
};

/// The final line with direction of travel line_sign * perp(dir(goal_theta)) (lines 1-3); b_m is
/// the object's half-width.
SteerLine pose_steered_final_line(const PoseDef& c, const PoseWorkspace& w, double b_m, double line_sign);

/// The direction of travel (+1 or -1) for an object at O: the one whose approach, to P and then
/// along the line, is shortest, with a penalty for a run-up shortened by the walls.
double pose_steered_choose_sign(const PoseDef& c, const PoseWorkspace& w, double b_m, Vec2 O);

/// Lines 5-6 with the run-up: the point of the line nearest O, moved back to at least runup_m
/// before G (and not beyond t_max).
Vec2 pose_steered_P(const SteerDef& s, const SteerLine& l, Vec2 O);

/// The pure-pursuit carrot: in phase 0 toward P and on along the line, in phase 1 lookahead_m
/// ahead of O's projection on the final line (it may lie beyond G).
Vec2 pose_steered_carrot(const SteerDef& s, const SteerLine& l, Vec2 O, Vec2 P, int phase);

/// The push point's offset along perp(d) for heading error e (rad): -k_steer e, clamped.
double pose_steered_offset_m(const SteerDef& s, double heading_error_rad);

/// The first point of the shortest route from `from` to `to` that keeps `clearance_m` from the
/// object (a rectangle of half sizes a x b at `object`), over the corners of the enlarged
/// rectangle that lie inside the workspace; `to` itself when the straight way is clear.
Vec2 pose_steered_route(Pose object, double a_m, double b_m, double clearance_m, const PoseWorkspace& w, Vec2 from,
                        Vec2 to);

/// The corner (0: (0,0), 1: (W,0), 2: (0,H), 3: (W,H)) to regather in: the shortest way from
/// `from` to it and on to `then`, avoiding corners the object's route would block or that lie
/// near the object (the swarm would be trapped between it and the walls).
int pose_steered_corner(const PoseWorkspace& w, Pose object, double a_m, double b_m, Vec2 from, Vec2 then);

/// One step of the steered Alg. 2. st.phase: 0 = toward P (mode approach), 1 = along the final
/// line (follow); st.face, st.engaged: the pushed face and whether the swarm is on it (else mode
/// reposition); st.corner: regathering (mode regather, by h's thresholds); Mode::done while
/// holding. `b_m` is the object's half-width.
Command alg2_steered(const PoseDef& c, const PoseWorkspace& w, double b_m, const Measurement& m, ControllerState& st,
                     const HysteresisDef& h);

}  // namespace gs
