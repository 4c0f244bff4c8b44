// SPDX-License-Identifier: MIT
#include "hardware/vision/video_source.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace gs::hardware::vision {
namespace {

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}

// The first file of an image-sequence pattern, if any (OpenCV looks for the first of 0..4).
bool sequence_exists(const std::string& pattern) {
  for (int i = 0; i < 5; ++i) {
    char buf[4096];
    std::snprintf(buf, sizeof buf, pattern.c_str(), i);
    if (exists(buf)) return true;
  }
  return false;
}

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

VideoSource::VideoSource(const std::string& spec, const VideoSourceOptions& o) : spec_(spec), opt_(o) {
  if (spec.empty()) throw Error("video source: empty name");
  if (!(o.fps_fallback > 0)) throw Error("video source: the fallback frame rate must be positive");
  if (spec.find("://") != std::string::npos) {
    kind_ = "stream";
    const std::vector<int> params = {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, int(o.open_timeout_s * 1000),
                                     cv::CAP_PROP_READ_TIMEOUT_MSEC, int(o.read_timeout_s * 1000)};
    if (!cap_.open(spec, cv::CAP_FFMPEG, params))
      throw Error(fmt::format("{}: cannot open the stream (no answer within {} s, or not a video stream)", spec,
                              o.open_timeout_s));
  } else if (spec.rfind("/dev/video", 0) == 0) {
    kind_ = "camera";
    if (!exists(spec)) throw Error(spec + ": no such camera (V4L2 device)");
    if (!cap_.open(spec, cv::CAP_V4L2))
      throw Error(spec + ": cannot open the camera (V4L2): busy, or not a capture device");
  } else if (spec.find('%') != std::string::npos) {
    kind_ = "images";
    if (!sequence_exists(spec))
      throw Error(spec + ": no image of the sequence found (the pattern's first numbers 0..4 are missing)");
    if (!cap_.open(spec, cv::CAP_IMAGES)) throw Error(spec + ": cannot read the image sequence");
  } else {
    kind_ = "file";
    if (!exists(spec)) throw Error(spec + ": no such file");
    if (std::filesystem::is_directory(spec))
      throw Error(spec + ": a folder, not a video (for images give a pattern such as DIR/frame_%06d.png)");
    if (!cap_.open(spec, cv::CAP_FFMPEG))
      throw Error(spec + ": not a video that FFmpeg can read (corrupt or not a video file)");
  }
  fps_ = cap_.get(cv::CAP_PROP_FPS);
  if (kind_ == "images" || !(fps_ > 0 && fps_ < 1000)) fps_ = o.fps_fallback;
  if (kind_ == "file") {
    const double n = cap_.get(cv::CAP_PROP_FRAME_COUNT);
    if (n > 0 && n < 1e9) announced_ = long(n);
  }
  stream_times_ = kind_ != "images";
  // The first frame: it fixes the size and proves the source decodes.
  if (!cap_.read(first_) || first_.empty())
    throw Error(fmt::format("{}: {} opened but no frame could be decoded{}", spec,
                            kind_ == "file" ? "the file" : "the source", kind_ == "file" ? " (corrupt video?)" : ""));
  width_ = first_.cols;
  height_ = first_.rows;
  if (first_.type() != CV_8UC3) throw Error(spec + ": frames are not 8-bit colour images");
  t0_ms_ = cap_.get(cv::CAP_PROP_POS_MSEC);
  if (!std::isfinite(t0_ms_) || t0_ms_ < 0) stream_times_ = false;
  // A stream without timestamps (multipart JPEG, as HTTP cameras and the lock-step virtual rig
  // send): its rate is FFmpeg's guess (25 frames/s), so the caller's rate times it.
  if (!stream_times_ && kind_ == "stream") fps_ = o.fps_fallback;
  thread_ = std::thread([this] { run(); });
}

VideoSource::~VideoSource() {
  {
    std::lock_guard lk(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool VideoSource::grab(VideoFrame& f, std::string& why, bool& early) {
  cv::Mat m;
  if (!first_.empty()) {
    m = first_;
    first_.release();
  } else {
    const double t0 = now_s();
    if (!cap_.read(m) || m.empty()) {
      const double waited = now_s() - t0;
      if (kind_ == "stream" || kind_ == "camera") {
        early = waited >= 0.8 * opt_.read_timeout_s;
        why = early ? fmt::format("the {} stopped (no frame for {:.1f} s)", kind_, waited)
                    : fmt::format("the {} ended", kind_);
      } else if (kind_ == "file" && announced_ > 0 && next_index_ < announced_ - 1) {
        early = true;
        why = fmt::format("the file ends at frame {} of the {} it announces (truncated or corrupt)", next_index_,
                          announced_);
      } else {
        why = kind_ == "images" ? "the image sequence ended" : "end of file";
      }
      return false;
    }
  }
  if (m.cols != width_ || m.rows != height_) {
    size_message_ = fmt::format("{}: frame {} is {}x{}, the first was {}x{}: the camera's settings changed mid-run",
                                spec_, next_index_, m.cols, m.rows, width_, height_);
    return false;
  }
  double t = double(next_index_) / fps_;
  if (stream_times_) {
    const double ms = cap_.get(cv::CAP_PROP_POS_MSEC);
    if (std::isfinite(ms)) t = (ms - t0_ms_) / 1000.0;
  }
  if (next_index_ > 0 && !(t > last_t_)) t = last_t_ + 1.0 / fps_;  // a repeated or missing stamp
  last_t_ = t;
  f.bgr = m;
  f.t_s = t;
  f.index = next_index_++;
  f.decoded = std::chrono::steady_clock::now();
  return true;
}

void VideoSource::run() {
  for (;;) {
    {
      std::unique_lock lk(mu_);
      if (!opt_.live) cv_.wait(lk, [&] { return stop_ || int(queue_.size()) < opt_.queue; });
      if (stop_) return;
    }
    VideoFrame f;
    std::string why;
    bool early = false;
    const bool ok = grab(f, why, early);
    std::lock_guard lk(mu_);
    if (!ok) {
      done_ = true;
      early_ = early;
      if (!size_message_.empty()) {
        size_error_ = true;
        end_reason_ = size_message_;
      } else {
        end_reason_ = fmt::format("{} after {} frames (last at t = {:.3f} s)", why, read_, last_t_ < 0 ? 0.0 : last_t_);
      }
      cv_.notify_all();
      return;
    }
    ++read_;
    queue_.push_back(std::move(f));
    while (opt_.live && int(queue_.size()) > std::max(1, opt_.queue)) {
      queue_.pop_front();
      ++dropped_;
    }
    cv_.notify_all();
  }
}

bool VideoSource::next(VideoFrame& out) {
  bool timed_out = false;
  return next(out, 1e9, timed_out);
}

bool VideoSource::next(VideoFrame& out, double timeout_s, bool& timed_out) {
  timed_out = false;
  std::unique_lock lk(mu_);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::min(timeout_s, 1e6));
  if (!cv_.wait_until(lk, until, [&] { return !queue_.empty() || done_; })) {
    timed_out = true;
    return false;
  }
  if (!queue_.empty()) {
    out = std::move(queue_.front());
    queue_.pop_front();
    cv_.notify_all();
    return true;
  }
  if (size_error_) throw Error(end_reason_);
  return false;
}

std::string VideoSource::end_reason() const {
  std::lock_guard lk(mu_);
  return end_reason_;
}
bool VideoSource::ended_early() const {
  std::lock_guard lk(mu_);
  return early_;
}
long VideoSource::frames_read() const {
  std::lock_guard lk(mu_);
  return read_;
}
long VideoSource::frames_dropped() const {
  std::lock_guard lk(mu_);
  return dropped_;
}

}  // namespace gs::hardware::vision
