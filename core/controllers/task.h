// SPDX-License-Identifier: MIT
// The task logic: from the measured statistics to the swarm's goal and the global input.
//
// Each step, control() turns a Measurement (what an overhead camera could give: swarm mean,
// variance, mean velocity, the object's pose) into a Command (the goal for the swarm mean, the
// force u applied to every robot, the current mode). The laws themselves are the pure functions
// of torque.h, orientation.h, translation.h and line.h; this file holds the explicit state
// machines around them: target schedules, "reached" latches, the phases of line following,
// Alg. 1 and Alg. 2, and the variance hysteresis. The state lives in ControllerState, which the
// caller owns, so control() is a pure function of (scenario, measurement, state).
#pragma once

#include <cstdint>
#include <limits>

#include "core/controllers/line.h"
#include "core/geometry.h"
#include "core/scenario.h"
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
};
const char* to_string(Mode m);
/// Parses a mode name; returns false for an unknown one.
bool parse_mode(std::string_view s, Mode& out);

struct ControllerState {
  Mode mode = Mode::mean;
  bool regather = false;
  std::size_t target_index = 0;
  bool reached = false;  ///< orientation: latched until the next target
  int phase = 0;         ///< line / Alg. 2: 0 = approach, 1 = follow
  bool started = false;
  bool orienting = false;  ///< Alg. 2: turning the object in place before the next push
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

/// One control step. Pure apart from `state`, which carries the task's memory.
Command control(const Scenario& scenario, const Measurement& m, ControllerState& state);

}  // namespace gs
