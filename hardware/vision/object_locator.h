// SPDX-License-Identifier: MIT
// ObjectLocator: the pushed object's pose (a door on its hinge, or a free rectangle) from its
// colour and known size.
//
// Why it works this way: the object is the one thing of its colour on the table (the paper's
// Fig. 11 pink by default), so a chromaticity mask (colour over brightness, which the lights do
// not change) finds it. Its box is object_height_m tall, and an oblique camera sees its top and
// the side that faces the camera: the mask's far long edge is the top's edge (at the object's
// height), its near long edge the foot of the near side (on the table), unless a robot pressed
// against it hides that foot. So each boundary pixel of the mask's long edges is mapped to the
// table at the height of the edge it is (far: the top; near: the foot, used only where no
// robot-dark pixel lies just outside), moved half the width toward the axis, and the axis is
// fitted through those points: a line through the hinge pivot for a door (its known hinge fixes
// the fit, and the centre is pivot + L/2 along it), a least-squares line for a rectangle (its
// centre along the axis: the midpoint of the mask's extent, mapped at mid-height). Two passes:
// the first pose (all mask pixels at mid-height) tells the far edge from the near one. Units:
// metres, radians (the major axis, counter-clockwise from +x), table coordinates.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "core/scenario.h"
#include "hardware/vision/robot_detector.h"
#include "hardware/vision/table_camera.h"

namespace gs::hardware::vision {

struct ObjectModel {
  gs::ObjectKind kind = gs::ObjectKind::none;
  double length_m = 0, width_m = 0;     ///< major and minor axis
  double pivot_x_m = 0, pivot_y_m = 0;  ///< door: the hinge
  double pivot_radius_m = 0;
};

struct ObjectPose {
  double x_m = 0, y_m = 0, theta_rad = 0;
  int pixels = 0;  ///< mask pixels (half resolution)
};

class ObjectLocator {
 public:
  /// Throws gs::Error for a model without a size.
  ObjectLocator(const TableCamera& camera, const ObjectModel& model);
  /// The object's pose in a BGR frame, after `detector` looked at it (its gray image and
  /// background tell robots beside the object). False when too little of it is visible.
  bool locate(const cv::Mat& bgr, const RobotDetector& detector, ObjectPose& out);
  /// The object's outline in the image at a pose (its top), for previews.
  std::vector<cv::Point> outline_px(const ObjectPose& pose) const;

 private:
  bool locate_in(const cv::Mat& bgr, const cv::Rect& window, const RobotDetector& detector, ObjectPose& out);

  const TableCamera& camera_;
  ObjectModel model_;
  std::array<double, 3> chroma_{};  // the object's colour over its brightness (b, g, r)
  std::array<float, 3> chroma_f_{};
  cv::Rect last_box_;  // the object's pixels in the last frame
  bool have_box_ = false;
  double min_pixels_ = 10;
  double prev_theta_ = 0;
  bool have_prev_ = false;
};

}  // namespace gs::hardware::vision
