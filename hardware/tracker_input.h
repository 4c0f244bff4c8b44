// SPDX-License-Identifier: MIT
// TrackerInput: where `validate` gets its frames: tracker lines (TrackerSource: a file, a FIFO,
// tcp://127.0.0.1:PORT) or, with "camera:SOURCE", the overhead camera tracked in this process.
//
// Why it exists: the camera tracker (hardware/vision) is the one part of the project that links
// OpenCV, and the hardware library must not depend on it. So the camera input is a factory that
// hardware/vision registers when it is linked into the binary; validate asks for "camera:..." and
// gets an error naming the missing part when the binary was built without it.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/recording.h"
#include "core/scenario.h"
#include "hardware/tracker.h"

namespace gs::hardware {

class TrackerInput {
 public:
  virtual ~TrackerInput() = default;
  /// The next complete frame, as TrackerSource::next().
  virtual TrackerSource::Status next(TrackerFrame& out, double timeout_s) = 0;
  virtual const TrackerStats& stats() const = 0;
  /// The camera's rig (its [camera] table) when the frames come from a camera, else nullptr.
  virtual const RecordingRig* camera_rig() const { return nullptr; }
  /// One line on how the input went (the camera's summary), "" for tracker lines.
  virtual std::string summary() const { return ""; }
};

struct CameraInputSpec {
  std::string source;    ///< what follows "camera:" (a video, /dev/videoN, a URL)
  std::string rig_toml;  ///< the rig.toml holding the [camera] table
  const Scenario* scenario = nullptr;
  std::function<double()> clock_s;  ///< the caller's clock, for TrackerFrame::received_s
};
using CameraInputFactory = std::unique_ptr<TrackerInput> (*)(const CameraInputSpec&);

/// Called by hardware/vision at start-up.
void register_camera_input(CameraInputFactory factory);

/// "camera:SOURCE" -> the registered camera input (throws gs::Error without one, or without a
/// rig.toml); anything else -> TrackerSource(spec, options).
std::unique_ptr<TrackerInput> open_tracker_input(const std::string& spec, const TrackerOptions& options,
                                                 const std::string& rig_toml, const Scenario& scenario);

}  // namespace gs::hardware
