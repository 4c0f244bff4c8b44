// SPDX-License-Identifier: MIT
// Fitting 100 robots x 10 minutes at 10 Hz (target: under 30 s), free motion only and with a pushed
// object (both stages). Each recording is simulated once (not timed); the benchmarks time
// fit_recording on it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <numbers>

#include "core/run.h"
#include "fit/fit.h"

namespace {

// Simulates `s` for 10 minutes and reads it back as a recording with the fit tests' tracking
// faults: 2 mm noise, 5 % dropouts, 1 % outliers, and object_noise_m on the object's pose.
gs::Recording simulate_recording(gs::Scenario s, const std::string& name, double object_noise_m) {
  s.kilobot.heading_noise_rad = 0.1;
  s.run.duration_s = 600;
  gs::RecordOptions ro;
  ro.dir = (std::filesystem::temp_directory_path() / name).string();
  ro.noise_m = 0.002;
  ro.dropout = 0.05;
  ro.outliers = 0.01;
  ro.object_noise_m = object_noise_m;
  auto obs = gs::make_recorder(s, ro);
  gs::RunOptions o;
  o.quiet = true;
  o.observers.push_back(obs.get());
  gs::run_scenario(s, o);
  return gs::read_recording(ro.dir);
}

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
    return simulate_recording(s, "gs_fit_bench_rec", 0.0);
  }();
  return rec;
}

// Stage 1 alone on the 100 robots' recording: on free stretches (the default), or with
// state.range(0) = 1 on light-change segments (`fit --change-segments`, for comparison).
void BM_Fit100Robots10Minutes(benchmark::State& state) {
  const auto& rec = big_recording();
  const gs::Scenario base = gs::load_scenario("kilobot");
  gs::fit::FitOptions opt;
  opt.change_segments = state.range(0) == 1;
  for (auto _ : state) {
    auto r = gs::fit::fit_recording(rec, base, opt);
    benchmark::DoNotOptimize(r.calibration.speed_mps.value);
    state.counters["samples"] = double(r.calibration.samples);
    state.counters["segments"] = double(r.calibration.segments);
    state.counters["speed_mps"] = r.calibration.speed_mps.value.value_or(-1);
    state.counters["speed_sd"] = r.calibration.speed_mps.sd.value_or(-1);
    state.counters["tau_s"] = r.calibration.response_time_s.value.value_or(-1);
    state.counters["tau_sd"] = r.calibration.response_time_s.sd.value_or(-1);
  }
  state.counters["detections"] = double(rec.robots.size());
}
BENCHMARK(BM_Fit100Robots10Minutes)
    ->ArgName("change_segments")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Both stages: 94 robots in a 10-column pack (4 cm pitch) start 1.4 cm west of a 50 x 4 cm slat
// (0.3 friction, 1 g) and push it east under a program of E 10 s, N 5 s, W 5 s, S 5 s: each E
// phase closes the 5 cm the N, W, S legs opened and then pushes, so each 25 s cycle holds one
// pushing window (24 cycles; the slat moves 0.55 -> 1.47 m, 92 cm, stopping 1.4 cm short of the
// east wall at the end). 6 free robots (two rows at y = 0.12 and 0.27 m, simulated apart and
// merged as ids 100..105) add free motion for stage 1. 2 mm tracking noise, 5 % dropouts, 1 %
// outliers, 1 mm object noise. Counters: `mu`, `mu_sd` (truth 0.3; -1 = not identified),
// `windows` (pushing windows replayed), `replays`, `slat_travel_m`.
// Measured (build-fit, Release, 2 cores, load 1.5): 25 windows, 275 replays, mu = 0.2966 (sd
// 0.0177, -1.1 %), 8.5-9.6 s wall / 16.5-18.6 s CPU: under the 30 s target (about 65 ms of CPU
// per replay of 94 robots for 5 s, 11 frictions per window). Another tracking-noise seed gives
// 0.2812 (0.0153). The same bench shifted 10 cm west (pack 2.4 cm from the west wall at the
// start) has a cost that is flat within 5 % from mu 0.08 to 0.32, and the fit reports the
// friction as not identifiable (fit/README.md).
gs::Scenario push_scenario() {
  gs::Scenario s = gs::load_scenario("kilobot");
  s.object.kind = gs::ObjectKind::rectangle;
  s.object.length_m = 0.5;
  s.object.width_m = 0.04;
  s.object.x_m = 0.55;
  s.object.y_m = 0.6;
  s.object.theta_rad = std::numbers::pi / 2;
  s.object.density_kg_m2 = 0.05;
  s.physics.object_contact = gs::ObjectContact::coulomb;
  s.physics.object_ground_friction = 0.3;
  return s;
}

gs::Recording record(gs::Scenario s, const std::string& name) {
  // E 10 s, N 5 s, W 5 s, S 5 s: the pack pushes in the second half of each E phase and the N,
  // W, S legs regather it 5 cm behind the slat, so every 25 s cycle holds one 5 s pushing window.
  s.kilobot.program_masks = {4, 4, 1, 64, 16};
  s.kilobot.program_period_s = 5.0;
  return simulate_recording(s, name, 0.001);
}

const gs::Recording& push_recording() {
  static const gs::Recording rec = [] {
    gs::Scenario s = push_scenario();
    s.robots.count = 94;
    s.robots.layout = gs::Layout::grid;
    s.robots.grid_x0_m = 0.14;  // the pack's east rim 1 cm from the slat's west face
    s.robots.grid_y0_m = 0.4;
    s.robots.grid_columns = 10;
    s.robots.grid_pitch_m = 0.04;
    gs::Recording r = record(s, "gs_fit_bench_push");
    // 6 free robots in strips along the south and north edges, clear of the pack (which moves
    // between y = 0.38 and 0.82), give stage 1 its free motion.
    gs::Scenario f = gs::load_scenario("kilobot");
    f.robots.count = 6;
    f.robots.layout = gs::Layout::grid;
    f.robots.grid_x0_m = 0.08;
    f.robots.grid_y0_m = 0.12;
    f.robots.grid_columns = 3;
    f.robots.grid_pitch_m = 0.15;
    gs::Recording fs = record(f, "gs_fit_bench_push_free");
    for (auto d : fs.robots) {
      d.id += 100;
      r.robots.push_back(d);
    }
    std::stable_sort(r.robots.begin(), r.robots.end(),
                     [](const gs::Detection& a, const gs::Detection& b) { return a.t_s < b.t_s; });
    return r;
  }();
  return rec;
}

void BM_Fit100Robots10MinutesWithObject(benchmark::State& state) {
  const auto& rec = push_recording();
  const gs::Scenario base = push_scenario();
  gs::fit::FitOptions opt;
  for (auto _ : state) {
    auto r = gs::fit::fit_recording(rec, base, opt);
    benchmark::DoNotOptimize(r.calibration.ground_friction.value);
    state.counters["samples"] = double(r.calibration.samples);
    state.counters["object_samples"] = double(r.calibration.object_samples);
    state.counters["mu"] = r.calibration.ground_friction.value.value_or(-1);
    state.counters["mu_sd"] = r.calibration.ground_friction.sd.value_or(-1);
    state.counters["speed_mps"] = r.calibration.speed_mps.value.value_or(-1);
    state.counters["tau_s"] = r.calibration.response_time_s.value.value_or(-1);
    state.counters["speed_sd"] = r.calibration.speed_mps.sd.value_or(-1);
    state.counters["tau_sd"] = r.calibration.response_time_s.sd.value_or(-1);
    state.counters["windows"] = double(r.object_windows);
    state.counters["replays"] = double(r.object_replays);
    state.SetLabel(r.calibration.ground_friction.status);
  }
  state.counters["detections"] = double(rec.robots.size());
  state.counters["slat_travel_m"] = rec.object.back().x_m - rec.object.front().x_m;
}
BENCHMARK(BM_Fit100Robots10MinutesWithObject)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
