// SPDX-License-Identifier: MIT
// The tracker's accuracy on rendered 1920x1080 footage of rig-door: 97 kilobots packed against
// the door's tip (100..110 s of the run, C = L: the pack pressed there, the controller switching
// between the W and NW lights almost every frame), a camera 2 m up with a slight tilt and roll
// and lens distortion, H.264 (crf 18). Targets: detection recall and precision >= 99 %, position
// RMS <= 2 mm, at most 1 id switch per 10,000 robot-frames, the door within 3 mm and 0.5 deg in
// every frame. The measured figures are printed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "core/recording.h"
#include "hardware/vision/camera_tracker.h"
#include "hardware/vision/testing/footage.h"
#include "hardware/vision/track_setup.h"
#include "hardware/vision/video_source.h"

namespace gs::hardware::vision {
namespace {

std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::path(::testing::TempDir()) / ("gs_vision_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

struct Tracked {
  testing::Score score;
  long frames = 0, light_changes = 0;
  double track_s = 0;
  TrackerSummary tracks;
};

Tracked track_footage(const testing::Footage& f) {
  TrackSetup setup = make_track_setup(f.rig_toml, &f.scenario);
  VideoSource src(f.video);
  fit_image_size(setup.rig, src.width(), src.height(), f.rig_toml, f.video);
  CameraTracker tracker(setup.rig, setup.options);
  testing::Scorer scorer;
  Tracked out;
  VideoFrame vf;
  const auto t0 = std::chrono::steady_clock::now();
  while (src.next(vf)) {
    const std::size_t k = std::size_t(vf.index);
    EXPECT_LT(k, f.frame_t_s.size());
    if (k >= f.frame_t_s.size()) break;
    const double t = f.frame_t_s[k];
    EXPECT_NEAR(vf.t_s, t - f.frame_t_s.front(), 1e-3);  // the stream's timestamps
    const CameraFrame r = tracker.process(vf.bgr, t, vf.index);
    std::vector<std::pair<int, cv::Point2d>> tracked;
    for (const auto& x : r.robots) tracked.push_back({x.id, x.p_m});
    const auto& truth = f.run.snapshots[render::snapshot_at_time(f.run, t)];
    EXPECT_NEAR(truth.t_s, t, 1e-6) << "footage frames must be snapshots";
    const auto& row = testing::row_at(f.run, t);
    scorer.frame(truth.robots, tracked, true, row.object_x_m, row.object_y_m, row.object_theta_rad, r.has_object,
                 r.object.x_m, r.object.y_m, r.object.theta_rad);
    if (k > 0 && f.frame_mask[k] != f.frame_mask[k - 1]) ++out.light_changes;
    ++out.frames;
  }
  out.track_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.score = scorer.score();
  out.tracks = tracker.tracks();
  return out;
}

TEST(TrackingAccuracy, RigDoorPackedAt1080p) {
  testing::FootageSpec spec;
  spec.camera.width_px = 1920;
  spec.camera.height_px = 1080;
  spec.camera.tilt_rad = 0.012;
  spec.camera.roll_rad = 0.02;
  spec.camera.fill = 0.9;
  spec.camera.dist = {-0.06, 0.015, 0.0003, -0.0002, 0};
  const testing::Footage f = testing::make_footage(spec, temp_dir("accuracy"));
  const Tracked t = track_footage(f);
  const auto& s = t.score;
  std::printf(
      "rig-door 1920x1080, %ld frames (%ld light changes): recall %.4f precision %.4f, position RMS %.3f mm (max "
      "%.2f), "
      "id switches %ld (%.2f per 10,000 robot-frames over %ld)\n",
      t.frames, t.light_changes, s.recall(), s.precision(), 1e3 * s.rms_m(), 1e3 * s.max_err_m, s.id_switches,
      s.switches_per_10k(), s.truth);
  std::printf("door: %ld frames, position RMS %.3f mm (max %.3f), angle RMS %.4f deg (max %.4f)\n", s.object_frames,
              1e3 * std::sqrt(s.object_sum_sq_m2 / std::max(1L, s.object_frames)), 1e3 * s.object_max_pos_m,
              std::sqrt(s.object_sum_sq_deg2 / std::max(1L, s.object_frames)), s.object_max_deg);
  std::printf("tracks: %ld started, %ld lost, %ld gaps bridged, %ld estimated switches; render %.1f s, track %.1f s\n",
              t.tracks.tracks_started, t.tracks.tracks_lost, t.tracks.gaps_bridged, t.tracks.estimated_switches,
              f.render_s, t.track_s);
  EXPECT_EQ(t.frames, 300);
  EXPECT_GT(t.light_changes, 100);  // the lights switch all the time
  EXPECT_GE(s.recall(), 0.99);
  EXPECT_GE(s.precision(), 0.99);
  EXPECT_LE(s.rms_m(), 0.002);
  EXPECT_LE(s.switches_per_10k(), 1.0);
  EXPECT_GE(s.truth, 10000);
  EXPECT_EQ(s.object_frames, t.frames);
  EXPECT_LE(s.object_max_pos_m, 0.003);
  EXPECT_LE(s.object_max_deg, 0.5);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(std::filesystem::path(f.video).parent_path());
}

}  // namespace
}  // namespace gs::hardware::vision
