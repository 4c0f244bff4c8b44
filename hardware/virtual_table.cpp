// SPDX-License-Identifier: MIT
#include "hardware/virtual_table.h"

#include "core/error.h"

namespace gs::hardware {
namespace {

// The scenario with its lights held dark from the first step: a one-slot program of mask 0,
// which World applies until the first set_light_override().
Scenario dark_rig(const Scenario& s) {
  if (s.physics.input != RobotInput::lights)
    throw Error("virtual rig: scenario '" + s.name + "' is not a kilobot scenario (physics.input must be \"lights\")");
  Scenario d = s;
  d.kilobot.program_masks = {0.0};
  d.kilobot.program_period_s = 1e9;
  return d;
}

}  // namespace

VirtualTable::VirtualTable(const Scenario& s) : world_(dark_rig(s)) {}

void VirtualTable::step(std::uint8_t mask) {
  world_.set_light_override(mask);
  world_.step();  // throws gs::Error if the simulation became unstable
}

TrackerFrame VirtualTable::frame() const {
  TrackerFrame f;
  f.t_s = time_s();
  const auto pos = world_.robot_positions();
  f.robots.reserve(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) f.robots.push_back({std::int64_t(i), pos[i].x, pos[i].y});
  const auto& m = world_.measurement();
  if (m.has_object)
    f.objects.push_back({scenario().object.kind == ObjectKind::door ? "door" : "object", m.object.x_m, m.object.y_m,
                         m.object.theta_rad});
  return f;
}

}  // namespace gs::hardware
