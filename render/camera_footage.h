// SPDX-License-Identifier: MIT
// The camera's frames of a saved run: which state each video frame shows.
//
// Why it exists: a camera films at its own rate (30 frames/s), while a run saves robot
// snapshots every run.robots_every steps (rig-door: 10 Hz). A frame at time t shows the
// snapshot at t when there is one; otherwise the robots are interpolated linearly between the
// snapshots around t (the object and the lights come from trajectory.csv, usually every step:
// the object's pose is interpolated between its rows, the lights are those of the last row at
// or before t). The footage says how many frames were interpolated, so that ground truth for
// a tracker is taken from exact snapshots (record with run.robots_every = 2 for 30 Hz).
#pragma once

#include <string>

#include "core/scenario.h"
#include "render/camera_view.h"
#include "render/run_reader.h"

namespace gs::render {

class CameraFootage {
 public:
  /// Frames at t = first snapshot + start_s + k / fps while t <= the last snapshot (and, with
  /// duration_s >= 0, t < start + duration). Throws gs::Error for fps <= 0 or no frame.
  CameraFootage(const RunData& run, const gs::Scenario& scenario, double fps, double start_s = 0,
                double duration_s = -1);
  long frames() const { return frames_; }
  double fps() const { return fps_; }
  double time_s(long k) const { return t0_ + double(k) / fps_; }
  /// The state filmed at frame k; *interpolated = robots interpolated between snapshots.
  CameraScene scene(long k, bool* interpolated = nullptr) const;
  /// Frames whose robots are interpolated (0 when every frame time has a snapshot).
  long interpolated_frames() const { return interpolated_; }
  /// The table's static contents, for CameraView.
  const CameraGeometry& geometry() const { return geometry_; }

 private:
  bool exact(double t, std::size_t& snap) const;

  const RunData& run_;
  CameraGeometry geometry_;
  double fps_ = 30, t0_ = 0;
  long frames_ = 0, interpolated_ = 0;
};

}  // namespace gs::render
