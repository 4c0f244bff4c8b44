// SPDX-License-Identifier: MIT
// gs::render::VideoPipe: frames piped to `ffmpeg` as raw RGB, encoded to H.264.
//
// Why it exists: camera footage is long (30 frames/s) and large (1920x1080); writing a PNG per
// frame first (render/video.h's way) costs more than rendering it. Here each frame goes down a
// pipe to one ffmpeg process (Debian package ffmpeg, run without a shell) that encodes as it
// comes. A file is written under a temporary name and renamed into place by finish(), so a
// failed or interrupted encode leaves no half-written video; a URL (tcp://HOST:PORT?listen=1,
// udp://, rtsp://...) is handed to ffmpeg as an MPEG-TS stream, for a live camera. When ffmpeg
// fails, the gs::Error holds its error output.
#pragma once

#include <sys/types.h>

#include <string>

#include "render/image/image.h"

namespace gs::render {

struct VideoPipeOptions {
  double fps = 30.0;
  int crf = 18;                     ///< x264 quality (lower = better, larger)
  std::string preset = "veryfast";  ///< x264 preset
  bool low_latency = false;         ///< x264 zerolatency tuning, a key frame every second (streams)
  /// Motion JPEG instead of H.264: every frame a JPEG of its own (quality `mjpeg_q`, 2 = best ..
  /// 31), encoded on one thread; a stream is multipart JPEG (mpjpeg), each part with its length.
  /// A reader can then decode each frame as soon as its bytes arrived, where H.264 in MPEG-TS
  /// is held back by the reader's parser (which ends a frame only when the next one begins) and
  /// its decoder threads (one frame each): what a lock-step loop, one frame then its answer, needs.
  bool mjpeg = false;
  int mjpeg_q = 3;
};

class VideoPipe {
 public:
  /// Starts ffmpeg writing `out` (a path ending in .mp4/.mkv/.avi, or a URL with "://").
  /// Throws gs::Error when ffmpeg cannot be started or the size is not positive.
  VideoPipe(const std::string& out, int width_px, int height_px, const VideoPipeOptions& options = {});
  /// Without finish(): stops ffmpeg and removes the temporary file.
  ~VideoPipe();
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;

  /// Sends one frame (RGB, the pipe's size). Throws gs::Error when ffmpeg has exited (its
  /// message included) or the image has the wrong size.
  void write(const Image& frame);
  /// Ends the input, waits for ffmpeg and, for a file, renames it into place. Throws gs::Error
  /// when ffmpeg failed.
  void finish();
  /// Stops ffmpeg from another thread (a write() blocked on it then fails); the destructor or
  /// finish() still reaps it.
  void abort();
  long frames() const { return frames_; }
  bool is_stream() const { return stream_; }

 private:
  std::string fail_message(const std::string& what);
  void cleanup();

  std::string out_, tmp_, log_;
  int width_ = 0, height_ = 0;
  bool stream_ = false, finished_ = false;
  int fd_ = -1;
  pid_t pid_ = -1;
  long frames_ = 0;
};

}  // namespace gs::render
