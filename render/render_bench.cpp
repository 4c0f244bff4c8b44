// SPDX-License-Identifier: MIT
// Frames per second at 1280x720 with 4x MSAA: rendering alone, PNG encoding alone (per zlib
// level), and end to end (render + PNG writing on the worker pool), for 144 and 1,000 robots.
// Target: >= 30 frames/s end to end for 144 robots on a 2-core machine.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "render/frame_png.h"
#include "render/png_pool.h"
#include "render/renderer.h"
#include "render/run_scene.h"

namespace {

using namespace gs::render;

// A door-task frame: robots in a square block pressing on the door, with overlay and trails.
Scene bench_scene(int robots) {
  SceneGeometry g;
  g.scenario_name = "bench";
  g.workspace_width_m = 37.333333333333336;
  g.workspace_height_m = 21.0;
  g.robot_count = robots;
  g.object_kind = ObjectKind::door;
  g.object_length_m = 12.0;
  g.object_width_m = 0.2;
  g.pivot_m = {18.666666666666668, 0.2};
  g.pivot_radius_m = 0.5;
  FrameRecord r;
  r.step = 600;
  r.t_s = 10.0;
  r.mode = "push";
  r.object_theta_rad = 1.2;
  r.object_x_m = 18.666666666666668 + 6.0 * std::cos(1.2);
  r.object_y_m = 0.2 + 6.0 * std::sin(1.2);
  const int cols = static_cast<int>(std::ceil(std::sqrt(robots)));
  std::vector<RobotSample> rs;
  double mx = 0, my = 0;
  for (int i = 0; i < robots; ++i) {
    RobotSample s{8.0 + 0.4 * (i % cols), 3.0 + 0.4 * (i / cols), i % cols == cols - 1};
    mx += s.x_m;
    my += s.y_m;
    rs.push_back(s);
  }
  r.mean_x_m = mx / robots;
  r.mean_y_m = my / robots;
  r.var_x_m2 = r.var_y_m2 = 0.16 * robots / 12.0;
  r.goal_x_m = 20.0;
  r.goal_y_m = 8.0;
  r.u_x_N = 40.0;
  r.u_y_N = 10.0;
  Trails trails;
  for (long k = 0; k <= 600; k += 10) {
    FrameRecord t = r;
    t.step = k;
    t.mean_x_m = 2.0 + k * 0.01;
    trails.add(t, 10);
  }
  return build_scene(g, r, rs, trails);
}

std::unique_ptr<Renderer> make_renderer(benchmark::State& state) {
  try {
    return std::make_unique<Renderer>();
  } catch (const gs::Error& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

void BM_RenderFrame(benchmark::State& state) {
  auto r = make_renderer(state);
  if (!r) return;
  const Scene scene = bench_scene(static_cast<int>(state.range(0)));
  const ViewSettings view;  // 1280 x 720
  for (auto _ : state) benchmark::DoNotOptimize(r->render(scene, view));
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Arg(144)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

// PNG encoding of one 1280x720 frame: the image module's write_png (libpng's adaptive row
// filters) against write_frame_png (no filter), at zlib levels 1, 3, 6. Includes the fsync.
void png_encode(benchmark::State& state, bool frame_writer) {
  auto r = make_renderer(state);
  if (!r) return;
  const Image img = r->render(bench_scene(144), ViewSettings{});
  const std::string path = "/tmp/gs_render_bench_" + std::to_string(getpid()) + ".png";
  const int level = static_cast<int>(state.range(0));
  for (auto _ : state) {
    if (frame_writer) {
      write_frame_png(path, img, level);
    } else {
      write_png(path, img, level);
    }
  }
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
void BM_PngEncodeAdaptive(benchmark::State& state) { png_encode(state, false); }
void BM_PngEncodeFrame(benchmark::State& state) { png_encode(state, true); }
BENCHMARK(BM_PngEncodeAdaptive)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PngEncodeFrame)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->UseRealTime();

// End to end: render on this thread, PNG on the pool (arg 2: threads, 0 = one per core), zlib 3.
void BM_RenderAndWrite(benchmark::State& state) {
  auto r = make_renderer(state);
  if (!r) return;
  const Scene scene = bench_scene(static_cast<int>(state.range(0)));
  const ViewSettings view;
  const std::string dir = "/tmp/gs_render_bench_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  long n = 0;
  {
    PngWriterPool pool(static_cast<int>(state.range(1)), kFrameZlibLevel);
    for (auto _ : state) pool.submit(dir + "/frame_" + std::to_string(n++ % 64) + ".png", r->render(scene, view));
    pool.finish();  // inside the timed region's end: all frames written
  }
  std::filesystem::remove_all(dir);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndWrite)
    ->Args({144, 0})
    ->Args({1000, 0})
    ->Args({144, 1})
    ->Args({144, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
