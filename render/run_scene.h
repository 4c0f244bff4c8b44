// SPDX-License-Identifier: MIT
// From a run (live or saved) to a Scene: ONE function, build_scene(), for both.
//
// Why it exists: "a frame rendered live is identical to the same frame rendered from the saved
// run". Live frames (render/live_frames.h) and replayed frames (render/run_reader.h) first reduce
// their source to the same three plain records below, whose doubles are bit-identical in both
// cases (the core writes doubles in shortest round-trip form), and then call build_scene(). No
// drawing decision is taken anywhere else.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/scene.h"

namespace gs::render {

/// What does not change during a run (from the resolved scenario).
struct SceneGeometry {
  std::string scenario_name;
  std::string controller;  ///< controller type name, e.g. "torque"
  double workspace_width_m = 0.0;
  double workspace_height_m = 0.0;
  double wall_thickness_m = 0.2;
  double robot_radius_m = 0.2;
  int robot_count = 0;
  ObjectKind object_kind = ObjectKind::none;
  double object_length_m = 0.0;
  double object_width_m = 0.0;
  Vec2 pivot_m;
  double pivot_radius_m = 0.0;
  /// Pose tasks: the target position (the target angle comes from each trajectory row).
  std::optional<Vec2> target_position_m;
  /// Trails keep the rows whose step is a multiple of this (a multiple of the trajectory stride,
  /// so a replay has every row a live run used).
  long trail_every_steps = 10;
};

/// One trajectory.csv row, as the renderer needs it.
struct FrameRecord {
  long step = 0;
  double t_s = 0.0;
  std::string mode;
  double object_x_m = 0.0, object_y_m = 0.0, object_theta_rad = 0.0;
  double mean_x_m = 0.0, mean_y_m = 0.0;
  double var_x_m2 = 0.0, var_y_m2 = 0.0, cov_xy_m2 = 0.0;
  double goal_x_m = 0.0, goal_y_m = 0.0;
  double u_x_N = 0.0, u_y_N = 0.0;
  long n_contact = 0;
  double torque_input_Nm = 0.0, torque_contact_Nm = 0.0;
  std::optional<double> target_theta_rad;
  std::optional<TargetLine> line;
  int light_mask = -1;  ///< lights mode: the mask lit at this step; -1 = none (force mode, older files)
};

/// One robot of one robots.csv snapshot.
struct RobotSample {
  double x_m = 0.0;
  double y_m = 0.0;
  bool contact = false;  ///< rho_i
};

/// Past swarm means and object centres, fed in step order.
class Trails {
 public:
  /// Keeps the record when its step is a multiple of `every_steps`.
  void add(const FrameRecord& r, long every_steps);
  void clear();
  const std::vector<Vec2>& mean() const { return mean_; }
  const std::vector<Vec2>& object() const { return object_; }
  long last_step() const { return last_step_; }

 private:
  std::vector<Vec2> mean_, object_;
  long last_step_ = -1;
};

/// The scene of one frame. `robots` must hold geometry.robot_count samples (or be empty).
Scene build_scene(const SceneGeometry& geometry, const FrameRecord& record, std::span<const RobotSample> robots,
                  const Trails& trails);

}  // namespace gs::render
