// SPDX-License-Identifier: MIT
// TableCamera: image pixels <-> table coordinates for the tracker, from rig.toml's [camera].
//
// Why it exists: the detector works in pixels, the recording in metres on the table. With the
// four table corners alone, the map is the plane's homography (cv::getPerspectiveTransform) and
// every point is taken in the table's plane: a kilobot's top, 3 cm up, is then off its foot by
// up to a centimetre near the edges for a camera 2 m up, and the tracker's summary says so.
// With the intrinsics, pixels are undistorted (cv::undistortPoints), the camera's pose follows
// from the corners (cv::solvePnP), and a point seen at a pixel is placed where
// the ray meets the plane at its known height (robot_height_m, object_height_m): parallax
// corrected. Detections are mapped point by point (cv::perspectiveTransform or the ray), never by
// warping whole frames. Units: metres (table frame: origin SW corner, x east, y north, z up) and
// OpenCV pixels.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera_rig.h"

namespace gs::hardware::vision {

class TableCamera {
 public:
  /// Throws gs::Error when the corners give no homography or the pose puts the camera under
  /// the table.
  TableCamera(const CameraRig& camera, double table_width_m, double table_height_m);

  bool corrects_parallax() const { return pinhole_; }
  const CameraRig& rig() const { return rig_; }
  double table_width_m() const { return w_; }
  double table_height_m() const { return h_; }

  /// Pixels -> table points at height z_m (ignored without intrinsics).
  std::vector<cv::Point2d> to_table(const std::vector<cv::Point2d>& px, double z_m) const;
  /// Table points at height z_m -> pixels.
  std::vector<cv::Point2d> to_image(const std::vector<cv::Point2d>& table_m, double z_m) const;
  /// Pixels per metre at table point p (height z_m), the geometric mean of the local axes.
  double px_per_m(cv::Point2d p_m, double z_m) const;
  /// The camera centre (pinhole only), m.
  cv::Point3d centre_m() const { return centre_; }
  /// The table's outline in the image (the four corners, as given).
  std::vector<cv::Point> table_outline_px() const;

 private:
  CameraRig rig_;
  double w_, h_;
  bool pinhole_ = false;
  cv::Matx33d h_img_to_table_, h_table_to_img_;
  cv::Matx33d k_;
  std::vector<double> dist_;
  cv::Matx33d r_;  // table -> camera
  cv::Vec3d t_;
  cv::Point3d centre_;
};

}  // namespace gs::hardware::vision
