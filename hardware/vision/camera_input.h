// SPDX-License-Identifier: MIT
// The camera as validate's tracker input (`validate --tracker camera:SOURCE --rig rig.toml`):
// frames from VideoSource in live mode (the newest ones: a frame the loop had no time for is
// dropped, not queued), tracked by CameraTracker on a thread of their own, handed to the loop as
// TrackerFrames with the video's frame index. A frame's received_s is the moment it left the
// decoder, so validate's latency (frame -> light acknowledged) includes the tracking.
#pragma once

#include <memory>

#include "hardware/tracker_input.h"

namespace gs::hardware::vision {

/// Opens the camera; throws gs::Error for a bad rig.toml or a source that cannot be opened.
std::unique_ptr<TrackerInput> open_camera_input(const CameraInputSpec& spec);

}  // namespace gs::hardware::vision
