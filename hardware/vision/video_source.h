// SPDX-License-Identifier: MIT
// VideoSource: camera frames with their times, from anything OpenCV's VideoCapture reads.
//
// Why it exists: the tracker takes a video file (mp4, mkv, avi), an image sequence
// (frames/%06d.png), a V4L2 camera (/dev/video0) or a network stream (rtsp://, tcp://HOST:PORT,
// http:// MJPEG: the FFmpeg backend hands the URL to libavformat), and each fails its own way.
// Here every failure becomes a gs::Error or an end-of-stream reason naming the source:
//   * a missing file, or one no backend decodes: refused when opened;
//   * a network source that does not answer: open and read timeouts (CAP_PROP_OPEN_TIMEOUT_MSEC,
//     CAP_PROP_READ_TIMEOUT_MSEC), so a dead stream never blocks;
//   * a stream that stops: the end, with where it stopped, and whether that was early (a file
//     that decodes fewer frames than it says it has, a read error);
//   * a frame whose size differs from the first's: an error (the calibration no longer holds).
// Times: the stream's own (CAP_PROP_POS_MSEC) when it has them, increasing from the first
// frame; otherwise frame number / fps: image sequences and streams without timestamps
// (multipart JPEG) at `fps_fallback`, others at the source's rate. A background thread decodes ahead (a bounded queue),
// so decoding and tracking use two cores; `live` keeps only the newest frames, dropping older ones the tracker had no
// time for (a camera in the loop), and counts them.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>  // the CAP_* constants (the library is loaded by Capture)
#include <string>
#include <thread>

#include "hardware/vision/capture/capture.h"

namespace gs::hardware::vision {

struct VideoSourceOptions {
  double fps_fallback = 30;    ///< frames/s when the source gives no rate (image sequences)
  double open_timeout_s = 10;  ///< network sources
  double read_timeout_s = 5;   ///< network sources: no frame for this long ends the stream
  int queue = 8;               ///< frames decoded ahead
  bool live = false;           ///< keep only the newest frames (drop the oldest when full)
};

struct VideoFrame {
  cv::Mat bgr;
  double t_s = 0;
  long index = 0;
  std::chrono::steady_clock::time_point decoded;  ///< when it came out of the decoder
};

class VideoSource {
 public:
  /// Opens the source; throws gs::Error naming it when it cannot be opened or read.
  VideoSource(const std::string& spec, const VideoSourceOptions& options = {});
  ~VideoSource();
  VideoSource(const VideoSource&) = delete;
  VideoSource& operator=(const VideoSource&) = delete;

  /// The next frame; false at the end of the stream (see end_reason()). Throws gs::Error when a
  /// frame's size changed.
  bool next(VideoFrame& out);
  /// Waits at most timeout_s; false on timeout (timed_out() true) or at the end.
  bool next(VideoFrame& out, double timeout_s, bool& timed_out);

  const std::string& spec() const { return spec_; }
  std::string kind() const { return kind_; }  ///< "file", "images", "camera" or "stream"
  int width() const { return width_; }
  int height() const { return height_; }
  double fps() const { return fps_; }
  bool stream_timestamps() const { return stream_times_; }
  /// Why the stream ended ("" while it has not): "end of file", "the stream stopped (no frame
  /// for 5 s) after frame 120 at t = 4.000 s", ...
  std::string end_reason() const;
  /// True when the stream ended before it should have (a read error, a timeout, or fewer
  /// frames than a file announced).
  bool ended_early() const;
  long frames_read() const;
  long frames_dropped() const;  ///< live mode: decoded frames never handed out

 private:
  void run();  // the decoding thread
  bool grab(VideoFrame& f, std::string& why, bool& early);

  std::string spec_, kind_;
  Capture cap_;
  VideoSourceOptions opt_;
  int width_ = 0, height_ = 0;
  double fps_ = 0;
  long announced_ = -1;  // a file's frame count
  bool stream_times_ = false;
  double t0_ms_ = 0, last_t_ = -1;
  long next_index_ = 0;
  cv::Mat first_;  // the frame read while opening

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<VideoFrame> queue_;
  bool done_ = false, stop_ = false, early_ = false, size_error_ = false;
  std::string end_reason_, size_message_;
  long read_ = 0, dropped_ = 0;
  std::thread thread_;
};

}  // namespace gs::hardware::vision
