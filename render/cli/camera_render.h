// SPDX-License-Identifier: MIT
// `globalswarm render RUN --camera-rig rig.toml --out DIR [--video out.mp4] [--size WxH] [--fps F]`:
// the overhead camera's footage of a saved run (render/camera_view.h), piped to ffmpeg.
//
// DIR receives rig.toml (the run's rig, the camera, camera_hz = the frame rate: what `globalswarm
// track` needs) and frames.csv (frame,t_s,light_mask,interpolated: which state each video frame
// shows); without --video, also the frames as frame_NNNNNN.png. Ground truth stays in the run's
// own files (robots.csv, trajectory.csv).
#pragma once

#include <string>

namespace gs::render::cli {

struct CameraRenderArgs {
  std::string run_dir, camera_rig, out, video, size;
  double fps = 0;          ///< 0: 30 frames/s
  double start_s = 0;      ///< from the first snapshot
  double duration_s = -1;  ///< < 0: to the last snapshot
  int crf = 18;
  bool quiet = false;
};

/// Renders the footage; throws gs::Error for bad input before any output is written.
void render_camera_footage(const CameraRenderArgs& args);

}  // namespace gs::render::cli
