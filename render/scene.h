// SPDX-License-Identifier: MIT
// gs::render::Scene: everything one frame shows, as plain data.
//
// Why it exists: a frame is a pure function of (Scene, ViewSettings). The scene is built by ONE
// function (render/run_scene.h: build_scene) from either the live world or a saved run, so the
// two give the same pixels. Units: metres, radians, newtons; world frame y up, angles counter-
// clockwise from +x. Nothing here refers to GL.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gs::render {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

enum class ObjectKind { none, rectangle, door };

/// The manipulated object: a rectangle of `length_m` along its major axis and `width_m` across
/// it, centred on `centre_m`, major axis at `theta_rad` from +x. A door adds its hinge pivot.
struct ObjectShape {
  ObjectKind kind = ObjectKind::none;
  Vec2 centre_m;
  double length_m = 0.0;
  double width_m = 0.0;
  double theta_rad = 0.0;
  Vec2 pivot_m;                 ///< door only: hinge pivot-circle centre
  double pivot_radius_m = 0.0;  ///< door only
};

struct Robot {
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 0.2;
  bool contact = false;  ///< rho_i = 1: in the contact set of eq. (2)
};

/// Population statistics of the robot positions (divide by N).
struct SwarmStats {
  Vec2 mean_m;
  double var_x_m2 = 0.0;
  double var_y_m2 = 0.0;
  double cov_xy_m2 = 0.0;
};

/// A target pose, drawn as an outline of the object at that pose.
struct TargetPose {
  Vec2 centre_m;
  double theta_rad = 0.0;  ///< major-axis angle
  double length_m = 0.0;
  double width_m = 0.0;
};

/// A target line a*x + b*y + c = 0 (world metres).
struct TargetLine {
  double a = 0.0, b = 0.0, c = 0.0;
};

struct Scene {
  double workspace_width_m = 0.0;
  double workspace_height_m = 0.0;
  double wall_thickness_m = 0.2;  ///< walls fill [0, W] x [0, H] minus the free region inside

  ObjectShape object;
  std::vector<Robot> robots;
  std::optional<SwarmStats> swarm;
  std::optional<Vec2> goal_m;   ///< the controller's goal point for the swarm mean
  std::optional<Vec2> input_N;  ///< global input u, drawn as an arrow from the mean
  std::optional<TargetPose> target_pose;
  std::optional<TargetLine> target_line;
  std::vector<Vec2> mean_trail_m;          ///< past swarm means, oldest first
  std::vector<Vec2> object_trail_m;        ///< past object centres, oldest first
  std::vector<std::string> overlay_lines;  ///< text lines: time, mode, key figures (UTF-8)
};

}  // namespace gs::render
