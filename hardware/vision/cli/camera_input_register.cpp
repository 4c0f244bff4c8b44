// SPDX-License-Identifier: MIT
// Registers the camera input for `validate --tracker camera:SOURCE` (hardware/tracker_input.h).
// It lives in the command-line object library, which the binary always links whole.
#include "hardware/tracker_input.h"
#include "hardware/vision/camera_input.h"

namespace {
const bool registered = [] {
  gs::hardware::register_camera_input(&gs::hardware::vision::open_camera_input);
  return true;
}();
}  // namespace
