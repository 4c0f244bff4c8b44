// SPDX-License-Identifier: MIT
#include "hardware/vision/camera_input.h"

#include <fmt/format.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "hardware/vision/camera_tracker.h"
#include "hardware/vision/track_setup.h"
#include "hardware/vision/video_source.h"

namespace gs::hardware::vision {
namespace {

class CameraInput : public TrackerInput {
 public:
  explicit CameraInput(const CameraInputSpec& spec)
      : spec_(spec), setup_(make_track_setup(spec.rig_toml, spec.scenario)) {
    VideoSourceOptions vo;
    vo.live = true;
    vo.queue = 2;
    vo.fps_fallback = setup_.rig.camera_hz;
    source_ = std::make_unique<VideoSource>(spec.source, vo);
    fit_image_size(setup_.rig, source_->width(), source_->height(), spec.rig_toml, spec.source);
    if (source_->kind() != "images") setup_.rig.camera_hz = source_->fps();
    tracker_ = std::make_unique<CameraTracker>(setup_.rig, setup_.options);
    object_name_ = setup_.options.object.kind == gs::ObjectKind::door ? "door" : "object";
    thread_ = std::thread([this] { run(); });
  }
  ~CameraInput() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  TrackerSource::Status next(TrackerFrame& out, double timeout_s) override {
    std::unique_lock lk(mu_);
    if (!cv_.wait_for(lk, std::chrono::duration<double>(timeout_s), [&] { return !ready_.empty() || done_; }))
      return TrackerSource::Status::kTimeout;
    if (ready_.empty()) return TrackerSource::Status::kEnd;
    out = std::move(ready_.front());
    ready_.pop_front();
    ++stats_.frames;
    return TrackerSource::Status::kFrame;
  }
  const TrackerStats& stats() const override { return stats_; }
  const RecordingRig* camera_rig() const override { return &setup_.rig; }
  std::string summary() const override {
    std::lock_guard lk(mu_);
    const auto& t = tracks_;
    return fmt::format(
        "camera {}: {} frames tracked ({} dropped while the loop was busy), {:.2f} robots per frame, {} tracks "
        "started, {} lost, {} estimated id switches, tracking {:.1f} ms per frame; {}",
        spec_.source, tracked_, source_->frames_dropped() + dropped_here_,
        tracked_ ? double(robots_) / double(tracked_) : 0.0, t.tracks_started, t.tracks_lost, t.estimated_switches,
        tracked_ ? 1e3 * track_s_ / double(tracked_) : 0.0, end_.empty() ? "running" : end_);
  }

 private:
  void run() {
    try {
      VideoFrame vf;
      while (!stop_) {
        bool timed_out = false;
        if (!source_->next(vf, 0.1, timed_out)) {
          if (timed_out) continue;
          std::lock_guard lk(mu_);
          end_ = source_->end_reason();
          break;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const CameraFrame f = tracker_->process(vf.bgr, vf.t_s, vf.index);
        TrackerFrame tf;
        tf.t_s = f.t_s;
        tf.frame_index = f.index;
        // On the caller's clock: now, less the time since the frame left the decoder.
        const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - vf.decoded).count();
        tf.received_s = spec_.clock_s ? spec_.clock_s() - since : 0.0;
        for (const auto& r : f.robots) tf.robots.push_back({r.id, r.p_m.x, r.p_m.y});
        if (f.has_object) tf.objects.push_back({object_name_, f.object.x_m, f.object.y_m, f.object.theta_rad});
        std::lock_guard lk(mu_);
        track_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++tracked_;
        robots_ += long(f.robots.size());
        tracks_ = tracker_->tracks();
        ready_.push_back(std::move(tf));
        while (ready_.size() > 2) {  // the loop fell behind: keep the newest
          ready_.pop_front();
          ++dropped_here_;
          ++stats_.gaps;
        }
        cv_.notify_all();
      }
    } catch (const Error& e) {
      std::lock_guard lk(mu_);
      end_ = e.what();
    }
    std::lock_guard lk(mu_);
    done_ = true;
    cv_.notify_all();
  }

  CameraInputSpec spec_;
  TrackSetup setup_;
  std::unique_ptr<VideoSource> source_;
  std::unique_ptr<CameraTracker> tracker_;
  std::string object_name_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<TrackerFrame> ready_;
  bool done_ = false;
  std::string end_;
  TrackerStats stats_;
  TrackerSummary tracks_;
  long tracked_ = 0, robots_ = 0, dropped_here_ = 0;
  double track_s_ = 0;
};

}  // namespace

std::unique_ptr<TrackerInput> open_camera_input(const CameraInputSpec& spec) {
  return std::make_unique<CameraInput>(spec);
}

}  // namespace gs::hardware::vision
