// SPDX-License-Identifier: MIT
// The rig's overhead camera as rig.toml's [camera] table describes it.
//
// Why it lives in core: a recording's rig.toml carries the camera (the tracker writes it, `fit`
// reads the folder as it is), and the renderer's synthetic camera and the tracker read the same
// table. core only holds and checks the numbers; the geometry (homography, pose, distortion) is
// done by render/camera_model.h (no OpenCV) and hardware/vision (OpenCV).
//
//   [camera]
//   table_corners_px = [[u, v], [u, v], [u, v], [u, v]]  # image positions of the SW, SE, NE, NW corners
//   image_size_px = [w, h]           # optional; checked against the video and the intrinsics
//   fx = 0.0                         # optional OpenCV intrinsics (px); when given, frames are
//   fy = 0.0                         # undistorted and the camera's pose follows from them and the
//   cx = 0.0                         # corners, so that positions are corrected for the robots' and
//   cy = 0.0                         # the object's height (parallax)
//   dist = [k1, k2, p1, p2, k3]      # optional, OpenCV's order; zeros when absent
//   robot_height_m = 0.03            # the kilobots' tops above the table (34 mm robots)
//   object_height_m = 0.03           # the pushed object's top above the table
//   object_rgb = [255, 105, 180]     # the object's colour (the pink of the paper's Fig. 11)
//   robot_polarity = "auto"          # "dark", "light" (robots against the table) or "auto"
//
// Pixel coordinates are OpenCV's: x right, y down, origin at the centre of the top-left pixel.
#pragma once

#include <array>
#include <string>

#include <toml++/toml.h>

namespace gs {

enum class RobotPolarity { automatic, dark, light };
const char* to_string(RobotPolarity p);

struct CameraRig {
  bool present = false;  ///< rig.toml had a [camera] table
  /// Image positions (px) of the table's SW, SE, NE and NW corners, in that order.
  std::array<std::array<double, 2>, 4> table_corners_px{};
  int image_width_px = 0, image_height_px = 0;  ///< 0 = not given
  bool has_intrinsics = false;                  ///< fx, fy, cx, cy given
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  std::array<double, 5> dist{};  ///< k1, k2, p1, p2, k3
  double robot_height_m = 0.03;
  double object_height_m = 0.03;
  std::array<int, 3> object_rgb = {255, 105, 180};
  RobotPolarity robot_polarity = RobotPolarity::automatic;
};

/// Reads rig.toml's [camera] table. Every problem throws gs::Error naming the file, the line and
/// the key: unknown keys, numbers out of range, corners that are not a convex quadrilateral in
/// the order SW, SE, NE, NW (either orientation), only some of fx/fy/cx/cy, dist without them,
/// a principal point outside image_size_px, corners outside it.
CameraRig read_camera_table(const toml::table& table, const std::string& file, long table_line);

/// The [camera] table as TOML text ("[camera]\n..."), numbers in shortest round-trip form.
/// Empty when !camera.present.
std::string camera_table_toml(const CameraRig& camera);

/// True when the four points, taken in order, form a strictly convex quadrilateral (either
/// orientation) whose area is at least `min_area` (units of the points squared).
bool is_convex_quad(const std::array<std::array<double, 2>, 4>& p, double min_area);

}  // namespace gs
