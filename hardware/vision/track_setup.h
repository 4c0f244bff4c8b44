// SPDX-License-Identifier: MIT
// From the command line's names to a CameraTracker's settings: `track` and `validate --tracker
// camera:SOURCE` read the same rig.toml and scenario the same way.
//
// The camera is rig.toml's [camera] table (required). The robots' radius is the rig's
// robot_radius_m (33 mm kilobots by default). The object: its kind, size and (door) pivot from the
// scenario when one is given; rig.toml's object_length_m / object_width_m override the size; with
// no scenario, a size in rig.toml alone makes it a free rectangle.
#pragma once

#include <string>
#include <vector>

#include "core/recording.h"
#include "core/scenario.h"
#include "hardware/vision/camera_tracker.h"

namespace gs::hardware::vision {

struct TrackSetup {
  RecordingRig rig;
  CameraTrackerOptions options;
};

/// Throws gs::Error naming the file when rig.toml has no [camera] or the scenario cannot be read.
TrackSetup make_track_setup(const std::string& rig_toml, const std::string& scenario);
/// The same from a scenario already loaded (validate).
TrackSetup make_track_setup(const std::string& rig_toml, const Scenario* scenario);

/// Takes the video's frame size as the camera's image size, or checks it against rig.toml's
/// image_size_px; throws gs::Error naming both when they differ.
void fit_image_size(RecordingRig& rig, int width_px, int height_px, const std::string& rig_toml,
                    const std::string& source);

/// A light log (t_s,mask), checked as a recording's lights.csv.
std::vector<LightChange> read_light_log(const std::string& path);

}  // namespace gs::hardware::vision
