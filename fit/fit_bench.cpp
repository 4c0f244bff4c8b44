// SPDX-License-Identifier: MIT
// Fitting 100 robots x 10 minutes at 10 Hz (target: under 30 s), free motion only and with a pushed
// object (both stages). Each recording is simulated once (not timed); the benchmarks time
// fit_recording on it.
#include <benchmark/benchmark.h>

#include <algorithm>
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
  for (auto _ : state) {
    auto r = gs::fit::fit_recording(rec, base, opt);
    benchmark::DoNotOptimize(r.calibration.speed_mps.value);
    state.counters["samples"] = double(r.calibration.samples);
  }
  state.counters["detections"] = double(rec.robots.size());
}
BENCHMARK(BM_Fit100Robots10Minutes)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

// Both stages: 94 robots in a 10-column pack push a 50 x 4 cm slat (0.3 friction) east in the E
// phases of an E, N, W, S program (about 8 cm in 10 minutes), and 6 robots along the south edge,
// simulated apart and merged (ids 100..105), give stage 1 its free motion. The counter `mu` is
// the fitted friction (truth 0.3, -1 = not identified), `windows` the pushing windows replayed.
// The pack reaches the slat only near the end of each E phase: with the window selection from
// mean poses (fit/README.md) only 2 windows hold motion and the friction is not identifiable; the
// 10 windows of the former selection (two noisy samples 5 mm apart) were 9 that did not push.
gs::Scenario push_scenario() {
  gs::Scenario s = gs::load_scenario("kilobot");
  s.object.kind = gs::ObjectKind::rectangle;
  s.object.length_m = 0.5;
  s.object.width_m = 0.04;
  s.object.x_m = 0.74;
  s.object.y_m = 0.6;
  s.object.theta_rad = gs::kPi / 2;
  s.object.density_kg_m2 = 0.05;
  s.physics.object_contact = gs::ObjectContact::coulomb;
  s.physics.object_ground_friction = 0.3;
  return s;
}

gs::Recording record(gs::Scenario s, const std::string& name) {
  s.kilobot.program_masks = {4, 1, 64, 16};
  s.kilobot.program_period_s = 5.0;
  s.kilobot.heading_noise_rad = 0.1;
  s.run.duration_s = 600;
  gs::RecordOptions ro;
  ro.dir = (std::filesystem::temp_directory_path() / name).string();
  ro.noise_m = 0.002;
  ro.dropout = 0.05;
  ro.outliers = 0.01;
  ro.object_noise_m = 0.001;
  auto obs = gs::make_recorder(s, ro);
  gs::RunOptions o;
  o.quiet = true;
  o.observers.push_back(obs.get());
  gs::run_scenario(s, o);
  return gs::read_recording(ro.dir);
}

const gs::Recording& push_recording() {
  static const gs::Recording rec = [] {
    gs::Scenario s = push_scenario();
    s.robots.count = 94;
    s.robots.layout = gs::Layout::grid;
    s.robots.grid_x0_m = 0.3;
    s.robots.grid_y0_m = 0.4;
    s.robots.grid_columns = 10;
    s.robots.grid_pitch_m = 0.04;
    gs::Recording r = record(s, "gs_fit_bench_push");
    gs::Scenario f = gs::load_scenario("kilobot");
    f.robots.count = 6;
    f.robots.layout = gs::Layout::grid;
    f.robots.grid_x0_m = 0.15;
    f.robots.grid_y0_m = 0.15;
    f.robots.grid_columns = 6;
    f.robots.grid_pitch_m = 0.15;
    for (auto d : record(f, "gs_fit_bench_push_free").robots) {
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
    state.counters["windows"] = double(r.object_windows);
    state.counters["replays"] = double(r.object_replays);
    state.SetLabel(r.calibration.ground_friction.status);
  }
  state.counters["detections"] = double(rec.robots.size());
}
BENCHMARK(BM_Fit100Robots10MinutesWithObject)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
