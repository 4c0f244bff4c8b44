// SPDX-License-Identifier: MIT
// VirtualTable: simulated kilobots and the scenario's object on the rig's table, driven by a
// light mask that comes from outside (the virtual rig's fake firmware) instead of a controller.
//
// Why it exists: gs::World closes the loop itself (its controller picks the lights). The virtual
// rig must instead obey whatever `validate` switched on over the serial protocol, so this steps
// the same Box2D bodies (gs::Physics) with the same phototaxis rule as World's lights mode
// (core/kilobot.h: inverse-square weighted heading, first-order response, heading noise), with
// the mask as an input of step(). Units: SI, table frame (origin SW corner, x east, y north).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/geometry.h"
#include "core/kilobot.h"
#include "core/physics.h"
#include "core/scenario.h"
#include "hardware/tracker.h"

namespace gs::hardware {

class VirtualTable {
 public:
  /// Throws gs::Error unless the scenario is in lights mode (physics.input = "lights").
  explicit VirtualTable(const Scenario& scenario);

  /// Advances one physics.dt_s with `mask` (bit 0 = N ... bit 7 = NW) lit during the step.
  void step(std::uint8_t mask);

  double time_s() const { return double(step_) * sc_.physics.dt_s; }
  long step_index() const { return step_; }
  const Scenario& scenario() const { return sc_; }
  bool has_object() const { return phys_.has_object(); }
  Pose object_pose() const { return phys_.object_pose(); }
  /// What an overhead camera sees now: every robot (ids 0..N-1) and the object as "door" or
  /// "object" (centre of mass, major-axis angle).
  TrackerFrame frame() const;

 private:
  Scenario sc_;
  Physics phys_;
  kilobot::Lights lights_{};
  double drive_N_ = 0;
  long step_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace gs::hardware
