// SPDX-License-Identifier: MIT
#include "hardware/vision/camera_tracker.h"

#include <cmath>

#include "core/error.h"

namespace gs::hardware::vision {

CameraTracker::CameraTracker(const RecordingRig& rig, const CameraTrackerOptions& o)
    : rig_(rig),
      opt_(o),
      camera_(rig.camera, rig.rig.table_width_m, rig.rig.table_height_m),
      detector_(camera_, o.detector),
      tracker_(o.tracker) {
  if (o.object.kind != gs::ObjectKind::none) object_ = std::make_unique<ObjectLocator>(camera_, o.object);
}

CameraFrame CameraTracker::process(const cv::Mat& bgr, double t_s, long index) {
  CameraFrame f;
  f.index = index;
  f.t_s = t_s;
  detector_.detect(bgr, f.detections);
  const double z = rig_.camera.robot_height_m, r = opt_.detector.robot_radius_m;
  const double w = rig_.rig.table_width_m, h = rig_.rig.table_height_m;
  const bool door = opt_.object.kind == gs::ObjectKind::door;
  const cv::Point2d post(opt_.object.pivot_x_m, opt_.object.pivot_y_m);
  // Table positions; off the table (by more than half a robot) or on the hinge post: dropped.
  auto keep = [&](const cv::Point2d& p) {
    if (!(p.x > -r / 2 && p.x < w + r / 2 && p.y > -r / 2 && p.y < h + r / 2)) return false;
    if (door && std::hypot(p.x - post.x, p.y - post.y) < opt_.object.pivot_radius_m + r / 2) return false;
    return true;
  };
  auto to_table = [&](const std::vector<RobotDetection>& d) {
    std::vector<cv::Point2d> px;
    for (const auto& x : d) px.push_back(x.px);
    return camera_.to_table(px, z);
  };
  std::vector<cv::Point2d> pts;
  std::vector<RobotDetection> kept;
  {
    const auto on_table = to_table(f.detections);
    for (std::size_t i = 0; i < on_table.size(); ++i)
      if (keep(on_table[i])) {
        pts.push_back(on_table[i]);
        kept.push_back(f.detections[i]);
      } else {
        ++summary_.dropped_off_table;
      }
  }
  // A second look near tracked robots that the first pass did not find.
  const auto pred = tracker_.predict(t_s);
  std::vector<cv::Point2d> missing;
  for (const auto& p : pred) {
    bool found = false;
    for (const auto& q : pts)
      if (std::hypot(q.x - p.x, q.y - p.y) < 0.8 * r) {
        found = true;
        break;
      }
    if (!found && keep(p)) missing.push_back(p);
  }
  if (!missing.empty()) {
    const auto px = camera_.to_image(missing, z);
    std::vector<RobotDetection> extra;
    detector_.detect_near(px, 0.5 * detector_.radius_px(), extra);
    const auto on_table = to_table(extra);
    for (std::size_t i = 0; i < on_table.size(); ++i)
      if (keep(on_table[i])) {
        pts.push_back(on_table[i]);
        kept.push_back(extra[i]);
        ++f.second_chance;
      }
  }
  f.detections = kept;
  tracker_.update(t_s, pts, f.robots);
  if (object_) {
    f.has_object = object_->locate(bgr, detector_, f.object);
    summary_.object_frames += f.has_object;
  }
  ++summary_.frames;
  summary_.detections += long(pts.size());
  summary_.second_chance += f.second_chance;
  summary_.polarity = detector_.polarity();
  return f;
}

}  // namespace gs::hardware::vision
