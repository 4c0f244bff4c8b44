// SPDX-License-Identifier: MIT
// H.264 MP4 from numbered frames, through the `ffmpeg` command (Debian package ffmpeg).
//
// Why a command and not libav*: the libraries' API changes between releases and video is an
// optional output; the command line is stable. ffmpeg is run without a shell (no quoting
// problems), writes to a temporary name that is renamed into place on success, and its error
// output is passed on in the gs::Error when it fails.
#pragma once

#include <string>

namespace gs::render {

struct VideoOptions {
  double fps = 30.0;
  int crf = 20;  ///< x264 quality (lower = better, larger)
  std::string preset = "veryfast";
};

/// Encodes frames_dir/frame_000000.png ... (frame_count of them) into out_path (.mp4).
/// Throws gs::Error when ffmpeg is missing or fails.
void encode_video(const std::string& frames_dir, long frame_count, const std::string& out_path,
                  const VideoOptions& options = {});

}  // namespace gs::render
