// SPDX-License-Identifier: MIT
// What a controller sees and what it decides: the Measurement of one step, the Command it
// returns, the Mode it is in and the ControllerState that carries its memory between steps.
//
// Why it exists apart from task.h: the task functions (tasks.h, pose.h) and the dispatcher
// (task.h) share these types, and the laws (torque.h, orientation.h, ...) need none of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include "core/controllers/line.h"
#include "core/geometry.h"
#include "core/stats.h"

namespace gs {

struct Measurement {
  long step = 0;
  double t_s = 0.0;
  SwarmStats swarm;
  bool has_object = false;
  Pose object;   ///< COM and major-axis angle (unwrapped)
  Vec2 pivot_m;  ///< the door's hinge point (door only)
};

/// What the controller is doing; recorded in every trajectory row.
enum class Mode : std::uint8_t {
  mean,         ///< steering the mean to a fixed goal
  push,         ///< torque control of the door
  regather,     ///< variance control: gathering in a corner
  orient,       ///< orientation control
  park,         ///< orientation target reached: waiting at the park point
  translate,    ///< straight translation
  approach,     ///< line following, first phase (original law) / Alg. 2 phase 1
  follow,       ///< line following with perpendicular orientation
  translate_x,  ///< Alg. 1: along the goal's major axis
  translate_y,  ///< Alg. 1: across it
  done,         ///< goal reached: force off
  reposition,   ///< Alg. 2 steered: the swarm moves around the object to the face it must push
};
const char* to_string(Mode m);
/// Parses a mode name; returns false for an unknown one.
bool parse_mode(std::string_view s, Mode& out);

struct ControllerState {
  Mode mode = Mode::mean;  ///< the last mode other than regather (Alg. 1's stage, Alg. 2's "done")
  bool regather = false;
  std::size_t target_index = 0;
  bool reached = false;  ///< orientation: latched until the next target
  int phase = 0;         ///< line / Alg. 2: 0 = approach, 1 = follow
  bool started = false;
  bool orienting = false;  ///< Alg. 2: turning the object in place before the next push
  // Alg. 2's additions (controllers/pose.h)
  long done_step = -1;           ///< hold: the step the goal was reached; -1 while not done
  Vec2 hold_point_m;             ///< hold: where the swarm gathers once done
  double best_progress = 1e300;  ///< stall retreat: the best distance left + axis arc so far, m
  long progress_step = 0;        ///< ... and the step it was reached
  int progress_key = -1;         ///< the phase and turning flag the progress is measured for
  bool retreating = false;       ///< stall retreat: backing off to the regather corner
  // Alg. 2 steered (controllers/pose_steered.h)
  double line_sign = 0.0;  ///< the final line's direction of travel: +-perp(goal axis); 0 = not chosen
  int face = 0;            ///< the pushed broad face: +1 or -1 times perp(object axis) is the push; 0 = none
  bool engaged = false;    ///< the swarm is at the face and pushing
  int corner = -1;         ///< the workspace corner the swarm regathers in (0-3); -1 = not regathering
  long corner_step = -1;   ///< the step the swarm reached its regather corner; -1 = not yet
  Vec2 stall_mean_m;       ///< the swarm mean and the object pose at progress_step (stall test)
  Pose stall_object;
};

struct Command {
  Vec2 goal_m;
  Vec2 u_N;  ///< the force on every robot, eq. (4), or zero when the force is off
  Mode mode = Mode::mean;
  bool force_on = true;
  double target_theta_rad = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no target angle
  bool has_line = false;
  Line line;      ///< the line being followed, when has_line
  Vec2 push_dir;  ///< unit direction the task wants the object pushed; zero when none
};

}  // namespace gs
