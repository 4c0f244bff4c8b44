// SPDX-License-Identifier: MIT
// The task's own outcome, accumulated over a run for summary.json: how far the door turned,
// whether and when each orientation target was reached, how well translation held the angle,
// and how close line following and pose control came to their goals.
#pragma once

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
};

class OutcomeTracker {
 public:
  explicit OutcomeTracker(const Scenario& s, OutcomeTolerances tol = {});
  void observe(const TrajectoryRow& row);
  nlohmann::json finish() const;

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
};

}  // namespace gs
