// SPDX-License-Identifier: MIT
// VirtualTable: simulated kilobots and the scenario's object on the rig's table, driven by a
// light mask that comes from outside (the virtual rig's fake firmware) instead of a controller.
//
// Why it exists: the virtual rig must obey whatever `validate` switched on over the serial
// protocol, not what the scenario's own controller would choose. It is core's gs::World in
// lights mode (the kilobot model of core/kilobot.h: inverse-square weighted heading, first-order
// response, heading noise, Box2D contacts) with the lights held by World::set_light_override(),
// so the simulator and the virtual rig share one implementation of the motion rule. The world
// starts dark (mask 0). A mask given to step() is applied at the end of that step, as World
// applies every input, so it drives the robots from the next step on (1/60 s later at the
// default dt: less than a relay's switching time). Units: SI, table frame (origin SW corner, x
// east, y north).
#pragma once

#include <cstdint>

#include "core/geometry.h"
#include "core/scenario.h"
#include "core/world.h"
#include "hardware/tracker.h"

namespace gs::hardware {

class VirtualTable {
 public:
  /// Throws gs::Error unless the scenario is in lights mode (physics.input = "lights").
  explicit VirtualTable(const Scenario& scenario);

  /// Advances one physics.dt_s; `mask` (bit 0 = N ... bit 7 = NW) is lit from the end of it.
  void step(std::uint8_t mask);

  double time_s() const { return world_.time_s(); }
  long step_index() const { return world_.step_index(); }
  const Scenario& scenario() const { return world_.scenario(); }
  bool has_object() const { return world_.measurement().has_object; }
  Pose object_pose() const { return world_.measurement().object; }
  /// The mask driving the robots now (the last one given to step(); 0 at the start).
  int light_mask() const { return world_.light_mask(); }
  /// What an overhead camera sees now: every robot (ids 0..N-1) and the object as "door" or
  /// "object" (centre of mass, major-axis angle).
  TrackerFrame frame() const;

 private:
  World world_;
};

}  // namespace gs::hardware
