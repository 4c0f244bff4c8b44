// SPDX-License-Identifier: MIT
// CameraStream: the virtual rig's overhead camera, streamed as H.264 video
// (`virtual-rig SCENARIO --camera-url tcp://127.0.0.1:PORT`).
//
// Why it exists: with it, `validate --tracker camera:tcp://127.0.0.1:PORT` closes the whole loop
// with no hardware: the simulated table, filmed by render's CameraView, encoded by ffmpeg
// (render/video_pipe.h: MPEG-TS, zerolatency), decoded and tracked by validate, whose lights
// drive the simulated kilobots. Frames are rendered and encoded on a thread of their own, in
// order and none dropped, so that the stream's timestamps (frame / rate) are the simulation's
// times: when the renderer falls behind, submit() waits (the simulation slows rather than the
// video lying about time). The first frame is held by ffmpeg until a reader connects.
// llvmpipe is not involved (CameraView draws on the CPU), but rendering, encoding and tracking
// 1080p at 30 frames/s on two cores is out of reach, so the default is 1280x720 at the rig's
// camera rate. In lock-step the stream is Motion JPEG instead (CameraStreamOptions::lockstep).
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/camera_rig.h"
#include "core/scenario.h"
#include "hardware/virtual_table.h"

namespace gs::render {
class CameraView;
class VideoPipe;
}  // namespace gs::render

namespace gs::hardware {

struct CameraStreamOptions {
  std::string url;       ///< tcp://127.0.0.1:PORT (localhost only)
  std::string rig_toml;  ///< read when it exists (its [camera]); else the default camera is written there
  int width_px = 1280, height_px = 720;
  double camera_hz = 10;
  /// Lock-step (virtual-rig --lockstep): every frame must reach the reader's decoder, decoded,
  /// before the rig goes on. H.264 in MPEG-TS cannot do that: the reader's H.264 parser ends a
  /// frame only when the next one starts, and OpenCV's FFmpeg decoder (one thread per core, no
  /// way to set it in OpenCV 4.6) holds one frame per extra thread. So the stream is Motion JPEG
  /// as multipart parts with their lengths (render/video_pipe.h), which decodes each frame as it
  /// arrives; its frames carry no timestamps, and the reader times them by rig.toml's camera_hz.
  bool lockstep = false;
};

class CameraStream {
 public:
  /// Throws gs::Error for a bad URL, a rig.toml without [camera], or ffmpeg missing.
  CameraStream(const Scenario& scenario, const CameraStreamOptions& options);
  ~CameraStream();
  CameraStream(const CameraStream&) = delete;
  CameraStream& operator=(const CameraStream&) = delete;

  /// Queues the table as it is now as the next frame (waits while two are queued).
  void submit(const VirtualTable& table);
  /// True once a reader took the first frame.
  bool connected() const;
  /// Waits until ffmpeg listens on the URL's port (it does once it holds the first frame), so
  /// that a reader told the URL is not refused; throws gs::Error after timeout_s or when ffmpeg
  /// failed.
  void wait_listening(double timeout_s);
  /// Ends the stream (the queued frames first); returns the frames sent.
  long finish();
  const std::string& url() const { return url_; }
  const std::string& rig_toml() const { return rig_toml_; }
  /// An error of the render/encode thread ("" if none).
  std::string error() const;

 private:
  struct Frame;
  void run();

  std::string url_, rig_toml_;
  CameraRig camera_;
  std::unique_ptr<render::CameraView> view_;
  std::unique_ptr<render::VideoPipe> pipe_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::unique_ptr<Frame>> queue_;
  bool closing_ = false, connected_ = false;
  long sent_ = 0, next_index_ = 0;
  std::string error_;
  std::thread thread_;
};

}  // namespace gs::hardware
