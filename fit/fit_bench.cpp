// SPDX-License-Identifier: MIT
// Fitting 100 robots x 10 minutes at 10 Hz (target: under 30 s). The recording is simulated once
// (its cost is not timed); the benchmark times fit_recording on it.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/run.h"
#include "fit/fit.h"

namespace {

const gs::Recording& big_recording() {
  static const gs::Recording rec = [] {
    gs::Scenario s = gs::load_scenario("kilobot");
    s.robots.count = 100;
    s.robots.layout = gs::Layout::grid;
    s.robots.grid_x0_m = 0.12;
    s.robots.grid_y0_m = 0.12;
    s.robots.grid_columns = 13;  // 13 x 8 cells, 11 cm apart, over the 1.5 x 1.2 m table
    s.robots.grid_pitch_m = 0.11;
    s.kilobot.program_masks = {1, 4, 16, 64, 2, 32, 8, 128};
    s.kilobot.program_period_s = 5.0;
    s.kilobot.heading_noise_rad = 0.1;
    s.run.duration_s = 600;
    gs::RecordOptions ro;
    ro.dir = (std::filesystem::temp_directory_path() / "gs_fit_bench_rec").string();
    ro.noise_m = 0.002;
    ro.dropout = 0.05;
    ro.outliers = 0.01;
    auto obs = gs::make_recorder(s, ro);
    gs::RunOptions o;
    o.quiet = true;
    o.observers.push_back(obs.get());
    gs::run_scenario(s, o);
    return gs::read_recording(ro.dir);
  }();
  return rec;
}

void BM_Fit100Robots10Minutes(benchmark::State& state) {
  const auto& rec = big_recording();
  const gs::Scenario base = gs::load_scenario("kilobot");
  gs::fit::FitOptions opt;
  opt.threads = 2;
  for (auto _ : state) {
    auto r = gs::fit::fit_recording(rec, base, opt);
    benchmark::DoNotOptimize(r.calibration.speed_mps.value);
    state.counters["samples"] = double(r.calibration.samples);
  }
  state.counters["detections"] = double(rec.robots.size());
}
BENCHMARK(BM_Fit100Robots10Minutes)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
