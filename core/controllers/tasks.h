// SPDX-License-Identifier: MIT
// The tasks of the paper's §IV.a-d, one function each: from the settings of the task's own
// table and the step's Measurement to the goal of the swarm mean (a Command before variance
// control and the PD law, which controllers/task.h adds for every task).
//
// The laws themselves are pure functions (torque.h, orientation.h, translation.h, line.h); these
// functions hold what is around them: the schedule of orientation targets and its "reached"
// latch, and the phases of the original line law. The pose tasks (Alg. 1 and Alg. 2) are in
// pose.h. Each function reads only its own settings and its part of ControllerState.
#pragma once

#include "core/controllers/command.h"
#include "core/scenario.h"

namespace gs {

/// [controller.mean]: the fixed goal (goal_x_m, goal_y_m); mode mean.
Command mean_task(const MeanDef& c);

/// [controller.torque], eq. (5): the point C L along the door from its pivot (law paper), or the
/// original page's point from the door's COM (law original); mode push. door_length_m = L.
Command torque_task(const TorqueDef& c, double door_length_m, const Measurement& m);

/// [controller.orientation], eq. (6): the target is targets_rad[(step / target_every_steps) mod n]
/// (the first one when target_every_steps = 0). With park_when_reached, once the axis is within
/// reached_tol_rad of the target the task latches "reached" and parks the swarm (park_x_m,
/// park_y_m; the alt point for targets at or above 90 deg) until the next target; mode park.
/// Otherwise the goal is eq. (6) (law eq6) or the fixed-point law (law fixed-point); mode orient.
/// Uses st.target_index and st.reached.
Command orientation_task(const OrientationDef& c, const Measurement& m, ControllerState& st);

/// [controller.translation], eq. (7): push along push_dir_rad while turning the axis to
/// goal_theta_rad; mode translate.
Command translation_task(const TranslationDef& c, const Measurement& m);

/// [controller.line], eqs. (8)-(9): law paper has one phase, follow, with the target axis
/// perpendicular to the line. Law original first approaches with the axis at approach_theta_rad
/// (mode approach) and switches for good (st.phase = 1) once the COM is within approach_tol_m
/// (infinity norm) of its nearest point P on the line, as the original page did.
Command line_task(const LineDef& c, const Measurement& m, ControllerState& st);

}  // namespace gs
