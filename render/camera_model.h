// SPDX-License-Identifier: MIT
// gs::render::CameraModel: the rig's overhead camera as geometry, from rig.toml's [camera] table.
//
// Why it exists: synthetic camera footage (render/camera_view.h) must be drawn through the same
// optics the tracker inverts, without OpenCV in render (one target in hardware/vision links it,
// and its own implementation of the same maths is then tested against this one). Two models:
//  * corners only: the table plane is mapped to the image by the homography of the four corners;
//    heights are ignored (a robot's top is drawn where its foot is), as the tracker then assumes;
//  * intrinsics and corners: a pinhole camera with OpenCV's distortion model (k1, k2, p1, p2,
//    k3); its pose follows from the corners (undistorted, then the plane's homography decomposed
//    into a rotation and a translation), so a point above the table is seen off its foot
//    (parallax), as the real camera sees the kilobots' tops.
// Frames: table coordinates in metres (origin at the south-west corner, x east, y north, z up);
// pixels as OpenCV's (x right, y down, the centre of the top-left pixel at (0, 0)).
#pragma once

#include <array>

#include "core/camera_rig.h"
#include "core/scenario.h"

namespace gs::render {

struct TablePoint {
  double x_m = 0, y_m = 0;
};
struct Pixel {
  double u_px = 0, v_px = 0;
};

class CameraModel {
 public:
  /// The camera of `camera` over a table of width_m x height_m. Throws gs::Error when the
  /// corners do not give an invertible homography or a camera in front of the table.
  CameraModel(const CameraRig& camera, double table_width_m, double table_height_m);

  bool is_pinhole() const { return pinhole_; }
  /// Pixel of the table point (x, y) at height z (m above the table; ignored without intrinsics).
  Pixel project(double x_m, double y_m, double z_m) const;
  /// The point at height z_m seen at pixel (u, v): its footprint p0 + z * g (p0 on the table plane,
  /// g = the ray's horizontal drift per metre of height; zero without intrinsics). Returns false
  /// for a ray that does not go down toward the table.
  bool footprint(double u_px, double v_px, TablePoint& p0, TablePoint& g) const;
  /// The table point at height z_m seen at pixel (u, v); false as footprint().
  bool table_point(double u_px, double v_px, double z_m, TablePoint& p) const;
  /// Camera centre in table coordinates (pinhole only; m).
  std::array<double, 3> centre_m() const { return centre_; }
  /// Distorted pixel -> normalised undistorted image coordinates (the inverse of OpenCV's model,
  /// by fixed-point iteration; pinhole only).
  void undistort(double u_px, double v_px, double& xn, double& yn) const;
  /// Normalised undistorted coordinates -> distorted pixel (OpenCV's model; pinhole only).
  Pixel distort(double xn, double yn) const;

 private:
  bool pinhole_ = false;
  double fx_ = 0, fy_ = 0, cx_ = 0, cy_ = 0;
  std::array<double, 5> dist_{};
  std::array<double, 9> h_{}, h_inv_{};  // planar: table -> pixel and back (row-major 3x3)
  std::array<double, 9> r_{};            // pinhole: table -> camera rotation (row-major)
  std::array<double, 3> t_{}, centre_{};
};

/// A camera above the table, looking down, for tests and the virtual rig.
struct OverheadCameraDef {
  int width_px = 1280, height_px = 720;
  double height_m = 2.0;                  ///< camera centre above the table plane
  double fill = 0.92;                     ///< the table spans this fraction of the image's tighter side
  double offset_x_m = 0, offset_y_m = 0;  ///< camera centre east / north of the table's centre
  double tilt_rad = 0;                    ///< rotation about the image's horizontal axis
  double roll_rad = 0;                    ///< rotation about the optical axis
  std::array<double, 5> dist{};           ///< OpenCV distortion coefficients
  bool intrinsics = true;                 ///< false: the [camera] table gets the corners only
};

/// The [camera] table of that camera: its corners projected, its intrinsics (the principal point
/// at the image centre, square pixels). Throws gs::Error when the table is not in view.
CameraRig overhead_camera(const RigDef& rig, const OverheadCameraDef& def);

}  // namespace gs::render
