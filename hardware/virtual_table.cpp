// SPDX-License-Identifier: MIT
#include "hardware/virtual_table.h"

#include <cmath>

#include "core/error.h"
#include "core/world.h"

namespace gs::hardware {
namespace {

constexpr std::uint64_t kVirtualHeadingStream = 0x7669727468ULL;  // "virth"

double normal01(std::mt19937_64& g) {
  const double u1 = 1.0 - double(g() >> 11) * 0x1.0p-53, u2 = double(g() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
}

const Scenario& require_lights(const Scenario& s) {
  if (s.physics.input != RobotInput::lights)
    throw Error("virtual rig: scenario '" + s.name + "' is not a kilobot scenario (physics.input must be \"lights\")");
  return s;
}

}  // namespace

VirtualTable::VirtualTable(const Scenario& s)
    : sc_(require_lights(s)), phys_(s, robot_start_positions(s)), rng_(s.run.seed ^ kVirtualHeadingStream) {
  lights_ = kilobot::light_positions(s.rig);
  const double c = kilobot::box2d_damping_per_s(s.kilobot.response_time_s, s.physics.dt_s);
  drive_N_ = phys_.robot_mass_kg() * c * s.kilobot.speed_mps * kilobot::heading_noise_gain(s.kilobot.heading_noise_rad);
}

void VirtualTable::step(std::uint8_t mask) {
  const double sigma = sc_.kilobot.heading_noise_rad;
  const int n = phys_.robot_count();
  for (int i = 0; i < n; ++i) {
    Vec2 d = kilobot::light_direction(lights_, phys_.robot_position(i), mask);
    if (sigma > 0) {
      const double e = sigma * normal01(rng_), c = std::cos(e), sn = std::sin(e);
      d = {c * d.x - sn * d.y, sn * d.x + c * d.y};
    }
    phys_.apply_robot_force(i, drive_N_ * d);
  }
  phys_.step();
  ++step_;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = phys_.robot_position(i);
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw Error("virtual rig: the simulation became unstable (robot " + std::to_string(i) + ")");
  }
}

TrackerFrame VirtualTable::frame() const {
  TrackerFrame f;
  f.t_s = time_s();
  const int n = phys_.robot_count();
  f.robots.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const Vec2 p = phys_.robot_position(i);
    f.robots.push_back({i, p.x, p.y});
  }
  if (phys_.has_object()) {
    const Pose o = phys_.object_pose();
    f.objects.push_back({sc_.object.kind == ObjectKind::door ? "door" : "object", o.x_m, o.y_m, o.theta_rad});
  }
  return f;
}

}  // namespace gs::hardware
