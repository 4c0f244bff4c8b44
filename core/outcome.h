// SPDX-License-Identifier: MIT
// The task's own outcome, accumulated over a run for summary.json: how far the door turned,
// whether and when each orientation target was reached, how well translation held the angle,
// and how close line following and pose control came to their goals.
//
// Pose control is judged by one rule, the same for every pose controller (Alg. 1, Alg. 2 as
// printed and extended), so that they can be compared: the goal is *held* when the object's
// centre stays within 1 m of the goal on each world axis and its major axis within 5 deg of the
// goal angle for 30 s without a break; the time to goal is the start of that stretch. A run that
// never holds its goal failed, for the first of these causes that applies at its end:
//   wall     the object ends within 1 m of a wall (its rectangle, not only its centre);
//   split    the swarm's variance (either world axis) was above the regathering threshold
//            (controller.hysteresis.var_max_m2) for more than half of the last 60 s;
//   timeout  anything else.
// decided() says when the outcome can no longer change (the goal held), so that a run may stop
// there (run.stop_when_decided); a run never decided ends at its duration, the timeout.
#pragma once

#include <deque>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/run.h"

namespace gs {

/// Tolerances for "reached" in summaries and tests.
struct OutcomeTolerances {
  double pose_position_m = 1.5;     ///< pose: COM within this of the goal point
  double pose_angle_rad = 0.1745;   ///< pose: major axis within 10 deg of the goal angle
  double line_distance_m = 1.5;     ///< line: COM within this of the line
  double line_angle_rad = 0.1745;   ///< line: within 10 deg of perpendicular
  double orientation_rad = 0.0349;  ///< orientation: within 2 deg of the target
  // pose, "held" (see the file comment)
  double hold_axis_m = 1.0;                     ///< per world axis, m
  double hold_angle_rad = 0.08726646259971647;  ///< 5 deg
  double hold_s = 30.0;                         ///< without a break, s
  double wall_clearance_m = 1.0;                ///< "wall": the object's rectangle this near a wall, m
  double split_window_s = 60.0;                 ///< "split": over the last this many seconds ...
  double split_fraction = 0.5;                  ///< ... above the threshold for more than this fraction
};

class OutcomeTracker {
 public:
  explicit OutcomeTracker(const Scenario& s, OutcomeTolerances tol = {});
  void observe(const TrajectoryRow& row);
  nlohmann::json finish() const;
  /// True once the outcome can no longer change: a pose controller has held its goal.
  bool decided() const { return held_s_ >= 0; }

 private:
  Scenario sc_;
  OutcomeTolerances tol_;
  TrajectoryRow first_{}, last_{};
  bool any_ = false;
  std::map<std::string, double> mode_s_;
  // orientation: first time within tolerance of each scheduled target
  std::vector<nlohmann::json> targets_;
  double max_rotation_deg_ = 0.0;
  double max_abs_dtheta_after_advance_ = 0.0;
  double first_reached_line_s_ = -1.0, first_reached_pose_s_ = -1.0;
  // pose: the current stretch within the hold tolerances, and the one that held
  double inside_since_s_ = -1.0, held_s_ = -1.0;
  std::deque<bool> split_window_;  ///< per step over the last split_window_s: variance above threshold
  long split_count_ = 0;
};

/// The shortest distance (m) from the object's rectangle to the walls' inner faces; negative when
/// it overlaps them.
double object_wall_clearance_m(const Scenario& s, Pose object);

}  // namespace gs
