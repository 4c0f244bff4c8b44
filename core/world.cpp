// SPDX-License-Identifier: MIT
#include "core/world.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/kilobot.h"
#include "core/random.h"
#include "core/sanity.h"
#include "core/stats.h"

namespace gs {
namespace {

constexpr std::uint64_t kLayoutStream = 0x6c61796f7574ULL;  // "layout"
constexpr std::uint64_t kNoiseStream = 0x6e6f697365ULL;     // "noise"
constexpr std::uint64_t kHeadingStream = 0x68656164ULL;     // "head"

}  // namespace

std::vector<Vec2> robot_start_positions(const Scenario& s) {
  const auto& r = s.robots;
  const auto& w = s.workspace;
  std::vector<Vec2> p;
  p.reserve(std::size_t(r.count));
  if (r.layout == Layout::grid) {
    for (int i = 0; i < r.count; ++i)
      p.push_back(
          {r.grid_x0_m + r.grid_pitch_m * (i % r.grid_columns), r.grid_y0_m + r.grid_pitch_m * (i / r.grid_columns)});
  } else {
    std::mt19937_64 g(s.run.seed ^ kLayoutStream);
    const double min_d2 = 4 * r.radius_m * r.radius_m;
    const long max_tries = 1000L * r.count;
    long tries = 0;
    while (int(p.size()) < r.count) {
      if (++tries > max_tries)
        throw Error(
            fmt::format("robots: could not place {} non-overlapping robots of radius {} m in the random box "
                        "after {} tries",
                        r.count, r.radius_m, max_tries));
      Vec2 q{r.box_x0_m + r.radius_m + (r.box_x1_m - r.box_x0_m - 2 * r.radius_m) * uniform01(g),
             r.box_y0_m + r.radius_m + (r.box_y1_m - r.box_y0_m - 2 * r.radius_m) * uniform01(g)};
      bool ok = true;
      for (const auto& o : p)
        if (dot(q - o, q - o) < min_d2) {
          ok = false;
          break;
        }
      if (ok) p.push_back(q);
    }
  }
  const double lo = w.wall_inset_m - 1e-9;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i].x < lo || p[i].y < lo || p[i].x > w.width_m - lo || p[i].y > w.height_m - lo)
      throw Error(fmt::format("robots: robot {} starts at ({}, {}) m, outside the free region [{}, {}] x [{}, {}] m", i,
                              p[i].x, p[i].y, w.wall_inset_m, w.width_m - w.wall_inset_m, w.wall_inset_m,
                              w.height_m - w.wall_inset_m));
  return p;
}

World::World(const Scenario& s) : World(s, robot_start_positions(s), {}) {}

World::World(const Scenario& s, const std::vector<Vec2>& starts, const std::vector<Vec2>& velocities)
    : sc_(s), phys_(s, starts), rng_(s.run.seed ^ kNoiseStream), heading_rng_(s.run.seed ^ kHeadingStream) {
  sc_.robots.count = int(starts.size());
  for (std::size_t i = 0; i < velocities.size() && i < starts.size(); ++i)
    phys_.set_robot_velocity(int(i), velocities[i]);
  if (s.physics.input == RobotInput::lights) {
    lights_ = kilobot::light_positions(s.rig);
    const double c = kilobot::box2d_damping_per_s(s.kilobot.response_time_s, s.physics.dt_s);
    drive_N_ =
        phys_.robot_mass_kg() * c * s.kilobot.speed_mps * kilobot::heading_noise_gain(s.kilobot.heading_noise_rad);
  }
  pos_.resize(starts.size());
  vel_.resize(starts.size());
  measure();
  control();
  check_world(*this);
}

Vec2 World::torque_origin() const {
  if (sc_.object.kind == ObjectKind::door) return {sc_.object.pivot_x_m, sc_.object.pivot_y_m};
  return meas_.object.position();
}

void World::step() { advance(nullptr, -1); }

void World::step_with_force(Vec2 u_N) {
  if (sc_.physics.input == RobotInput::lights)
    throw Error(
        "a global force was given, but this scenario is in lights mode (physics.input = \"lights\"): give "
        "a light mask instead");
  if (!std::isfinite(u_N.x) || !std::isfinite(u_N.y))
    throw Error(fmt::format("the global force is not finite ({}, {}) N", u_N.x, u_N.y));
  advance(&u_N, -1);
}

void World::step_with_lights(int mask) {
  if (sc_.physics.input != RobotInput::lights)
    throw Error(
        "a light mask was given, but this scenario is in force mode (physics.input = \"force\"): give a "
        "global force instead");
  if (mask < 0 || mask > 255) throw Error(fmt::format("light mask {} is outside 0..255", mask));
  advance(nullptr, mask);
}

// Applies the input of this step (the controller's, decided at the end of the last one, or the
// override), then steps, measures and lets the controller decide the next one.
void World::advance(const Vec2* force_override, int mask_override) {
  if (sc_.physics.input == RobotInput::lights) apply_lights(unsigned(mask_override >= 0 ? mask_override : light_mask_));
  else apply_force(force_override ? *force_override : cmd_.u_N);
  phys_.step();
  ++step_;
  measure();
  control();
  check_world(*this);  // NaN or escaped bodies stop every user of World (core/sanity.h)
}

void World::measure() {
  const int n = phys_.robot_count();
  for (int i = 0; i < n; ++i) {
    pos_[std::size_t(i)] = phys_.robot_position(i);
    vel_[std::size_t(i)] = phys_.robot_velocity(i);
  }
  phys_.touching(pairs_, on_object_);
  rho_ = gs::contact_set(n, pairs_, on_object_);
  n_contact_ = 0;
  for (auto r : rho_) n_contact_ += r;
  meas_.step = step_;
  meas_.t_s = time_s();
  meas_.swarm = swarm_stats(pos_, vel_);
  meas_.has_object = phys_.has_object();
  meas_.object = phys_.object_pose();
  meas_.pivot_m = {sc_.object.pivot_x_m, sc_.object.pivot_y_m};
  torque_contact_ = meas_.has_object ? phys_.robot_contact_torque(torque_origin()) : 0.0;
}

void World::control() {
  cmd_ = gs::control(sc_, meas_, ctrl_);
  torque_input_ = meas_.has_object ? input_torque(pos_, rho_, cmd_.u_N, torque_origin()) : 0.0;
  if (sc_.physics.input != RobotInput::lights) return;
  const auto& prog = sc_.kilobot.program_masks;
  unsigned mask;
  if (light_override_ >= 0) {
    mask = unsigned(light_override_);
  } else if (!prog.empty()) {
    // Step-based slot index: exact at slot boundaries, unlike floor(t / period).
    const long per = std::max(1L, std::lround(sc_.kilobot.program_period_s / sc_.physics.dt_s));
    mask = unsigned(prog[std::size_t((step_ / per) % long(prog.size()))]);
  } else {
    mask = cmd_.force_on ? kilobot::choose_lights(sc_.kilobot, cmd_.u_N, time_s()) : 0u;
  }
  light_mask_ = int(mask);
}

void World::apply_force(Vec2 u_N) {
  const bool overdamped = sc_.physics.robot_dynamics == RobotDynamics::overdamped;
  const double noise = sc_.noise.brownian_force_N;
  const int n = phys_.robot_count();
  for (int i = 0; i < n; ++i) {
    if (overdamped) phys_.set_robot_velocity(i, {0.0, 0.0});
    Vec2 f = u_N;
    if (noise > 0) {
      const double a = 2 * std::numbers::pi * uniform01(rng_), m = noise * uniform01(rng_);
      f = f + m * dir(a);
    }
    phys_.apply_robot_force(i, f);
  }
}

void World::apply_lights(unsigned mask) {
  const double sigma = sc_.kilobot.heading_noise_rad;
  const int n = phys_.robot_count();
  for (int i = 0; i < n; ++i) {
    Vec2 d = kilobot::light_direction(lights_, pos_[std::size_t(i)], mask);
    if (sigma > 0) {
      const double e = sigma * normal01(heading_rng_), c = std::cos(e), sn = std::sin(e);
      d = {c * d.x - sn * d.y, sn * d.x + c * d.y};
    }
    phys_.apply_robot_force(i, drive_N_ * d);
  }
}

}  // namespace gs
