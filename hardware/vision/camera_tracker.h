// SPDX-License-Identifier: MIT
// CameraTracker: one camera frame in, the robots (with their ids) and the object out, in table
// coordinates. The pipeline `globalswarm track` and `validate --tracker camera:` share.
//
// Per frame: RobotDetector finds robots' tops in pixels; TableCamera puts them on the table at
// the robots' height (parallax corrected when the intrinsics are known); detections off the
// table or on the door's hinge post are dropped; the tracks' predicted positions get a second
// look at a lower score (a tracked robot deep in a pack whose outline the first pass found too
// short); RobotTracker gives the ids; ObjectLocator the object's pose.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/recording.h"
#include "hardware/vision/object_locator.h"
#include "hardware/vision/robot_detector.h"
#include "hardware/vision/robot_tracker.h"
#include "hardware/vision/table_camera.h"

namespace gs::hardware::vision {

struct CameraTrackerOptions {
  DetectorOptions detector;
  TrackerOptions tracker;
  ObjectModel object;  ///< kind none = no object
};

struct CameraFrame {
  long index = 0;  ///< the video's frame number
  double t_s = 0;
  std::vector<TrackedRobot> robots;
  std::vector<RobotDetection> detections;  ///< pixels, all accepted ones (for previews)
  bool has_object = false;
  ObjectPose object;
  int second_chance = 0;  ///< robots found near a prediction at the lower score
};

struct CameraSummary {
  long frames = 0;
  long detections = 0;
  long object_frames = 0;
  long second_chance = 0;
  long dropped_off_table = 0;  ///< detections outside the table or on the hinge post
  RobotPolarity polarity = RobotPolarity::automatic;
};

class CameraTracker {
 public:
  /// The rig's camera must be present and its image size known. Throws gs::Error otherwise.
  CameraTracker(const RecordingRig& rig, const CameraTrackerOptions& options);
  CameraTracker(const CameraTracker&) = delete;
  CameraTracker& operator=(const CameraTracker&) = delete;

  /// One BGR frame (the camera's size) at time t_s (increasing).
  CameraFrame process(const cv::Mat& bgr, double t_s, long index);
  const CameraSummary& summary() const { return summary_; }
  const TrackerSummary& tracks() const { return tracker_.summary(); }
  const TableCamera& camera() const { return camera_; }
  const RobotDetector& detector() const { return detector_; }
  const ObjectLocator* object_locator() const { return object_.get(); }

 private:
  RecordingRig rig_;
  CameraTrackerOptions opt_;
  TableCamera camera_;
  RobotDetector detector_;
  RobotTracker tracker_;
  std::unique_ptr<ObjectLocator> object_;
  CameraSummary summary_;
};

}  // namespace gs::hardware::vision
