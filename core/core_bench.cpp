// SPDX-License-Identifier: MIT
// The simulator's speed: the door task with our controller, statistics and logging layer,
// against Box2D stepping the same bodies alone (the same start, the same recorded force on every
// robot at every step, the same velocity reset), at 144, 1,000 and 10,000 robots.
//
//   build/globalswarm-bench --benchmark_filter=Door
// Counters: per_step (seconds per step), and x_real_time = simulated seconds per second, both per
// second of CPU time (Google Benchmark divides rates by CPU time; on a busy machine the wall time,
// the "Time" column, is longer).
//
// BM_PackedPushBox2D checks the premise of the simulator's speed target ("Box2D alone steps a
// packed 144-disc push on a hinged door, at 10/10 iterations, in about 0.15 ms") in plain Box2D
// 2.4.1, with the push force as its argument:
//   build/globalswarm-bench --benchmark_filter=PackedPush
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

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
  return load_scenario(
      "door", {"robots.count=" + std::to_string(n), "robots.grid_columns=" + std::to_string(cols),
               "robots.grid_x0_m=1.0", "robots.grid_y0_m=1.0", "workspace.width_m=" + std::to_string(width),
               "workspace.height_m=" + std::to_string(height), "object.pivot_x_m=" + std::to_string(side + 12.0),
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
  state.counters["per_step"] =
      benchmark::Counter(total_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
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

// --- Box2D alone on a packed push -------------------------------------------------------------

/// A packed push on the door preset's door, in Box2D 2.4.1 alone (a b2World with no contact
/// listener and none of gs::Physics): the preset's walls (37.33 x 21 m, restitution 1), its door
/// (12 x 0.2 m at 100/30 kg/m^2, vertical, hinged at its lower end to a static 0.5 m pivot disc
/// at (18.67, 0.2) m) and n discs of radius 0.2 m at 1 kg/m^2 (restitution 0.1, linear damping
/// 1.017 1/s, as the preset's robots), packed hexagonally against the door's left face, centred
/// 7.5 m (C = 5/8 L) above the pivot. Every step each disc gets the same force, perpendicular to
/// the door and into its left face, so that the pack stays packed and turns the door clockwise.
///
/// The floor: in the preset the walls stand 0.2 m inside the workspace, so the floor's surface is
/// at the pivot's height and the door's lower corner dips into it as soon as the door turns; the
/// floor contact and the hinge then pull against each other and Box2D's position iterations
/// never meet their stop test. preset_floor = false puts the floor 0.2 m lower, clear of the door.
struct PackedPushDef {
  double force_N = 14.0;       ///< on every disc, every step
  bool reset_velocity = true;  ///< the preset's overdamped model: disc velocities zeroed each step
  bool preset_floor = true;    ///< floor surface at y = 0.2 m (the preset) or at y = 0
  int discs = 144;
  int discs_per_column = 12;  ///< along the door, at 0.4 m pitch; columns 0.35 m apart
  int velocity_iterations = 10, position_iterations = 10;
  double dt_s = 1.0 / 60.0;
};

class PackedPush {
 public:
  explicit PackedPush(const PackedPushDef& def) : def_(def), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
    world_->SetContinuousPhysics(true);
    const float width_m = 37.333333f, height_m = 21.0f, inset_m = 0.2f, t_m = 2.0f;
    const float floor_m = def.preset_floor ? inset_m : 0.0f;
    b2BodyDef ground_def;
    b2Body* ground = world_->CreateBody(&ground_def);
    const float walls[4][4] = {{width_m / 2, floor_m - t_m, width_m / 2 + 2 * t_m, t_m},
                               {width_m / 2, height_m - inset_m + t_m, width_m / 2 + 2 * t_m, t_m},
                               {inset_m - t_m, height_m / 2, t_m, height_m / 2 + 2 * t_m},
                               {width_m - inset_m + t_m, height_m / 2, t_m, height_m / 2 + 2 * t_m}};
    for (const auto& w : walls) {
      b2PolygonShape box;
      box.SetAsBox(w[2], w[3], b2Vec2(w[0], w[1]), 0.0f);
      b2FixtureDef fd;
      fd.shape = &box;
      fd.friction = 0.0f;
      fd.restitution = 1.0f;
      ground->CreateFixture(&fd);
    }

    const b2Vec2 pivot(18.666667f, 0.2f);
    const float length_m = 12.0f, door_width_m = 0.2f;
    b2BodyDef door_def;
    door_def.type = b2_dynamicBody;
    door_def.position = pivot + b2Vec2(0.0f, length_m / 2);
    door_def.angle = 0.5f * b2_pi;
    door_ = world_->CreateBody(&door_def);
    b2PolygonShape door_box;
    door_box.SetAsBox(length_m / 2, door_width_m / 2);
    b2FixtureDef door_fd;
    door_fd.shape = &door_box;
    door_fd.density = 100.0f / 30.0f;
    door_fd.friction = 0.0f;
    door_fd.restitution = 0.0f;
    door_->CreateFixture(&door_fd);
    b2BodyDef pivot_def;
    pivot_def.position = pivot;
    b2Body* pivot_body = world_->CreateBody(&pivot_def);
    b2CircleShape pivot_disc;
    pivot_disc.m_radius = 0.5f;
    pivot_body->CreateFixture(&pivot_disc, 0.0f);
    b2RevoluteJointDef hinge;
    hinge.Initialize(pivot_body, door_, pivot);
    world_->CreateJoint(&hinge);

    const float r_m = 0.2f, pitch_m = 2 * r_m, row_m = pitch_m * std::sqrt(3.0f) / 2;
    b2CircleShape disc;
    disc.m_radius = r_m;
    b2FixtureDef disc_fd;
    disc_fd.shape = &disc;
    disc_fd.density = 1.0f;
    disc_fd.friction = 0.0f;
    disc_fd.restitution = 0.1f;
    const int per_column = def.discs_per_column;
    const float y0_m = pivot.y + 7.5f - 0.5f * pitch_m * float(per_column - 1);
    for (int i = 0; i < def.discs; ++i) {
      const int column = i / per_column, k = i % per_column;
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      // 1 mm gaps: the pack closes up in the settling steps.
      bd.position.Set(pivot.x - door_width_m / 2 - r_m - 0.001f - (row_m + 0.001f) * float(column),
                      y0_m + pitch_m * float(k) + (column % 2 ? r_m : 0.0f));
      bd.linearDamping = 1.0169492f;
      bd.angularDamping = 1.0169492f;
      b2Body* b = world_->CreateBody(&bd);
      b->CreateFixture(&disc_fd);
      discs_.push_back(b);
    }
  }

  /// One step: the quasistatic door loses its velocity (the preset's object_contact), every disc
  /// loses its velocity (if reset_velocity) and gets the force, then Box2D steps.
  void step() {
    door_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    door_->SetAngularVelocity(0.0f);
    const float a = door_->GetAngle();
    const b2Vec2 f_N = float(def_.force_N) * b2Vec2(std::sin(a), -std::cos(a));
    for (b2Body* b : discs_) {
      if (def_.reset_velocity) b->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
      b->ApplyForceToCenter(f_N, true);
    }
    world_->Step(float(def_.dt_s), def_.velocity_iterations, def_.position_iterations);
  }

  b2World& world() { return *world_; }
  double door_angle_rad() const { return door_->GetAngle(); }
  int touching_contacts() const {
    int n = 0;
    for (const b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) n += c->IsTouching() ? 1 : 0;
    return n;
  }

 private:
  PackedPushDef def_;
  std::unique_ptr<b2World> world_;
  b2Body* door_ = nullptr;
  std::vector<b2Body*> discs_;
};

// Arguments: the force on each disc (N), whether velocities are reset (1) or carried over (0),
// and the floor (1: the preset's, at the hinge; 0: clear of the door). Each iteration builds the
// scene and lets the pack settle for 60 steps (1 s) untimed, then times 60 steps (1 s). Counters
// besides per_step and x_real_time: contacts (touching, after the timed steps), door_turn_deg
// (during the timed steps; the benchmark fails if the door does not turn), and the shares of
// Box2D's own step time (b2Profile) spent in collide (narrow phase), velocity and position (the
// island solver's iterations), broadphase (fixture synchronisation, new pairs) and toi
// (continuous collision).
void BM_PackedPushBox2D(benchmark::State& state) {
  PackedPushDef def;
  def.force_N = double(state.range(0));
  def.reset_velocity = state.range(1) != 0;
  def.preset_floor = state.range(2) != 0;
  constexpr int kSettleSteps = 60, kTimedSteps = 60;
  b2Profile sum{};
  double turn_deg = 0.0;
  int contacts = 0;
  for (auto _ : state) {
    state.PauseTiming();
    PackedPush push(def);
    for (int k = 0; k < kSettleSteps; ++k) push.step();
    const double angle0_rad = push.door_angle_rad();
    state.ResumeTiming();
    for (int k = 0; k < kTimedSteps; ++k) {
      push.step();
      const b2Profile& p = push.world().GetProfile();
      sum.step += p.step;
      sum.collide += p.collide;
      sum.solveVelocity += p.solveVelocity;
      sum.solvePosition += p.solvePosition;
      sum.broadphase += p.broadphase;
      sum.solveTOI += p.solveTOI;
    }
    state.PauseTiming();
    turn_deg = std::abs(push.door_angle_rad() - angle0_rad) * 180.0 / std::acos(-1.0);
    contacts = push.touching_contacts();
    state.ResumeTiming();
  }
  if (turn_deg < 0.1) state.SkipWithError("the door did not turn: not a push");
  const double steps = double(kTimedSteps) * double(state.iterations());
  state.counters["per_step"] = benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["x_real_time"] = benchmark::Counter(steps * def.dt_s, benchmark::Counter::kIsRate);
  state.counters["contacts"] = contacts;
  state.counters["door_turn_deg"] = turn_deg;
  const double total_ms = sum.step > 0.0f ? sum.step : 1.0;  // Box2D's own timing of its steps
  state.counters["collide"] = sum.collide / total_ms;
  state.counters["velocity"] = sum.solveVelocity / total_ms;
  state.counters["position"] = sum.solvePosition / total_ms;
  state.counters["broadphase"] = sum.broadphase / total_ms;
  state.counters["toi"] = sum.solveTOI / total_ms;
}

BENCHMARK(BM_DoorBox2DOnly)->Arg(144)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DoorWorld)->Arg(144)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DoorRun)->Arg(144)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PackedPushBox2D)
    ->ArgNames({"force_N", "reset", "preset_floor"})
    ->ArgsProduct({{3, 7, 14, 28}, {1, 0}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gs
