// SPDX-License-Identifier: MIT
// The simulator's speed: the door task with our controller, statistics and logging layer,
// against Box2D stepping the same bodies alone (the same start, the same recorded force on every
// robot at every step, the same velocity reset), at 144, 1,000 and 10,000 robots.
//
//   build/globalswarm-bench --benchmark_filter=Door
// Counters: per_step (wall seconds per step), and x_real_time = simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "core/physics.h"
#include "core/run.h"
#include "core/world.h"

namespace gs {
namespace {

// The door preset with n robots; larger swarms get a larger workspace and a door to their right.
Scenario door_with(int n) {
  if (n == 144) return load_scenario("door");
  const int cols = int(std::ceil(std::sqrt(double(n))));
  const double side = 0.4 * cols + 2.0;
  const double width = std::max(37.333333333333336, side + 25.0), height = std::max(21.0, side + 1.0);
  return load_scenario("door", {"robots.count=" + std::to_string(n), "robots.grid_columns=" + std::to_string(cols),
                                "robots.grid_x0_m=1.0", "robots.grid_y0_m=1.0",
                                "workspace.width_m=" + std::to_string(width),
                                "workspace.height_m=" + std::to_string(height),
                                "object.pivot_x_m=" + std::to_string(side + 12.0),
                                "controller.hysteresis.corner_y_m=" + std::to_string(height),
                                // A large grid starts above V_max = 9 m^2: without this it would
                                // regather at once, and 1,000 robots piled into a corner make
                                // Box2D's time-of-impact pass take ~230 ms per step.
                                "controller.hysteresis.enabled=false",
                                // The preset's K_p = 12 N/m drives a large swarm, whose mean starts
                                // 20-35 m from its goal, at 30-50 m/s. Box2D 2.4.1 stretches each
                                // moving proxy's fat AABB by 4x its displacement per step, so at that
                                // speed every disc overlaps hundreds of others: 250,000 contacts and
                                // seconds per step at 10,000 robots (measured). A tenth of the gain
                                // keeps the swarm at the door preset's speeds (about 5 m/s).
                                "controller.kp_N_per_m=1.2"});
}

long steps_for(int n) { return n <= 144 ? 1200 : (n <= 1000 ? 300 : 40); }

void report(benchmark::State& state, long steps, const Scenario& s) {
  const double total_steps = double(steps) * double(state.iterations());
  state.counters["per_step"] = benchmark::Counter(total_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["x_real_time"] = benchmark::Counter(total_steps * s.physics.dt_s, benchmark::Counter::kIsRate);
}

// Our whole layer: World (controller, statistics, contact set, torques) plus the run's CSV and
// JSON output (to tmpfs when available).
void BM_DoorRun(benchmark::State& state) {
  const int n = int(state.range(0));
  Scenario s = door_with(n);
  const long steps = steps_for(n);
  s.run.duration_s = double(steps) * s.physics.dt_s;
  const std::string dir = std::filesystem::exists("/dev/shm") ? "/dev/shm/gs-bench-run" : "gs-bench-run";
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  for (auto _ : state) benchmark::DoNotOptimize(run_scenario(s, o));
  std::filesystem::remove_all(dir);
  report(state, steps, s);
}

// World only: controller, statistics and contact set, no files.
void BM_DoorWorld(benchmark::State& state) {
  const int n = int(state.range(0));
  const Scenario s = door_with(n);
  const long steps = steps_for(n);
  for (auto _ : state) {
    World w(s);
    for (long k = 0; k < steps; ++k) w.step();
    benchmark::DoNotOptimize(w.measurement());
  }
  report(state, steps, s);
}

// Box2D alone, replaying the forces a World applied (recorded once, outside the timing).
void BM_DoorBox2DOnly(benchmark::State& state) {
  const int n = int(state.range(0));
  const Scenario s = door_with(n);
  const long steps = steps_for(n);
  std::vector<Vec2> forces;
  {
    World w(s);
    forces.push_back(w.command().u_N);
    for (long k = 0; k < steps; ++k) {
      w.step();
      forces.push_back(w.command().u_N);
    }
  }
  const auto starts = robot_start_positions(s);
  for (auto _ : state) {
    Physics p(s, starts);
    for (long k = 0; k < steps; ++k) {
      for (int i = 0; i < p.robot_count(); ++i) {
        p.set_robot_velocity(i, {0.0, 0.0});
        p.apply_robot_force(i, forces[std::size_t(k)]);
      }
      p.step();
    }
    benchmark::DoNotOptimize(p.object_pose());
  }
  report(state, steps, s);
}

BENCHMARK(BM_DoorBox2DOnly)->Arg(144)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DoorWorld)->Arg(144)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DoorRun)->Arg(144)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gs
