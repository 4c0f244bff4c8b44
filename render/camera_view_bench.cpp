// SPDX-License-Identifier: MIT
// Synthetic camera footage: frames per second of CameraView at 1920x1080 and 1280x720 with 100
// kilobots in a hexagonal pack and the door, the lights switching every frame (the background
// cache is remade each time), one drawing thread and one per core.
#include <benchmark/benchmark.h>

#include <cmath>

#include "render/camera_model.h"
#include "render/camera_view.h"

namespace {

using namespace gs::render;

CameraScene pack_scene(int robots) {
  CameraScene s;
  const double r = 0.0165;
  for (int i = 0; s.robots_m.size() < std::size_t(robots); ++i) {
    const int row = i / 12, col = i % 12;
    s.robots_m.push_back({0.6 + 2 * r * col + (row % 2) * r, 0.1 + std::sqrt(3.0) * r * row});
  }
  s.has_object = true;
  s.object_kind = gs::ObjectKind::door;
  s.object_theta_rad = 0.2;
  s.object_m = {0.02 + 0.455 * std::cos(0.2), 0.45 + 0.455 * std::sin(0.2)};
  return s;
}

void BM_CameraView(benchmark::State& state) {
  gs::RigDef rig;
  OverheadCameraDef d;
  d.width_px = int(state.range(0));
  d.height_px = int(state.range(1));
  d.dist = {-0.05, 0.01, 0, 0, 0};
  d.tilt_rad = 0.015;
  d.fill = 0.9;
  const gs::CameraRig cam = overhead_camera(rig, d);
  CameraGeometry g;
  g.rig = rig;
  g.object_length_m = 0.91;
  g.object_width_m = 0.02;
  g.pivot_m = {0.02, 0.45};
  g.pivot_radius_m = 0.02;
  CameraLook look;
  look.threads = int(state.range(2));
  CameraView view(cam, g, look);
  CameraScene s = pack_scene(100);
  long k = 0;
  for (auto _ : state) {
    s.frame_index = k;
    s.light_mask = (k++ % 2) ? 64u : 128u;  // W and NW alternate, as rig-door's controller does
    benchmark::DoNotOptimize(view.render(s).pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CameraView)
    ->Args({1920, 1080, 1})
    ->Args({1920, 1080, 0})
    ->Args({1280, 720, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
