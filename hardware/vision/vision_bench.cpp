// SPDX-License-Identifier: MIT
// The tracker's speed on 1920x1080 H.264 footage of 100 kilobots (rig-door with 100 robots,
// packed at the door, lights switching): the camera's rate must be kept live, >= 30 frames/s on
// two cores. BM_TrackVideo: decoding (VideoSource's thread) and tracking (this one) together,
// real time; BM_TrackFrame: the tracking of one decoded frame alone. The footage (3 s, 90
// frames) is rendered once, before the first run.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>

#include "hardware/vision/camera_tracker.h"
#include "hardware/vision/testing/footage.h"
#include "hardware/vision/track_setup.h"
#include "hardware/vision/video_source.h"

namespace {

using namespace gs::hardware::vision;

const testing::Footage& footage() {
  static const testing::Footage f = [] {
    testing::FootageSpec spec;
    spec.sets = {"robots.count=100"};
    spec.run_s = 103;
    spec.start_s = 100;
    spec.duration_s = 3;
    spec.camera.width_px = 1920;
    spec.camera.height_px = 1080;
    spec.camera.fill = 0.9;
    spec.camera.tilt_rad = 0.012;
    spec.camera.dist = {-0.06, 0.015, 0, 0, 0};
    const auto dir = (std::filesystem::temp_directory_path() / "gs_vision_bench").string();
    return testing::make_footage(spec, dir);
  }();
  return f;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

void BM_TrackVideo(benchmark::State& state) {
  const auto& f = footage();
  long frames = 0, robots = 0;
  for (auto _ : state) {
    TrackSetup setup = make_track_setup(f.rig_toml, &f.scenario);
    VideoSource src(f.video);
    fit_image_size(setup.rig, src.width(), src.height(), f.rig_toml, f.video);
    CameraTracker tracker(setup.rig, setup.options);
    VideoFrame vf;
    while (src.next(vf)) {
      const CameraFrame r = tracker.process(vf.bgr, vf.t_s, vf.index);
      robots += long(r.robots.size());
      ++frames;
    }
  }
  state.SetItemsProcessed(frames);
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
  state.counters["robots_per_frame"] = double(robots) / double(std::max(1L, frames));
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_TrackVideo)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

void BM_TrackFrame(benchmark::State& state) {
  const auto& f = footage();
  std::vector<VideoFrame> frames;
  {
    VideoSource src(f.video);
    VideoFrame vf;
    while (src.next(vf)) frames.push_back(vf);
  }
  TrackSetup setup = make_track_setup(f.rig_toml, &f.scenario);
  fit_image_size(setup.rig, frames.front().bgr.cols, frames.front().bgr.rows, f.rig_toml, f.video);
  auto tracker = std::make_unique<CameraTracker>(setup.rig, setup.options);
  std::size_t k = 0;
  double t = 0;
  for (auto _ : state) {
    if (k == frames.size()) {  // around again: a fresh tracker, times keep increasing
      k = 0;
      tracker = std::make_unique<CameraTracker>(setup.rig, setup.options);
    }
    benchmark::DoNotOptimize(tracker->process(frames[k].bgr, t, long(k)));
    ++k;
    t += 1.0 / 30;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrackFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
