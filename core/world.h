// SPDX-License-Identifier: MIT
// gs::World: the mutable state of one simulation (MuJoCo's mjData), stepped from a Scenario.
//
// One call of step() does what one frame of the original simulations did, in their order:
//   1. step the physics once (forces applied at the end of the previous step act now);
//   2. measure: swarm statistics from the post-step positions and velocities, the object pose,
//      the contact set rho_i (eq. 2) and the torque the robots' contacts delivered;
//   3. control: the task's goal and the global input u (controllers/task.h);
//   4. apply: reset every robot's velocity (overdamped dynamics), then the same force u (plus
//      optional Brownian noise) on every robot. In lights mode (physics.input = "lights") u's
//      direction selects the lit lights instead, and every robot gets its own drive force toward
//      them (core/kilobot.h) with damped dynamics and heading noise.
// The constructor performs 2-3 on the start state, so the first step is already decided. The
// input chosen in 3 is applied (4) when the next step begins, which changes nothing for step() and
// lets step_with_force() / step_with_lights() put another input in its place (a controller that
// lives outside the World: a Python one, a test's). The scenario's controller still runs after
// every step either way, so command() is always its decision for the current state.
//
// Reproducible: the same binary, scenario and seed give bit-identical states. The world watches
// itself: a NaN or a body outside the workspace stops it with gs::Error.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "core/controllers/task.h"
#include "core/geometry.h"
#include "core/kilobot.h"
#include "core/physics.h"
#include "core/scenario.h"

namespace gs {

/// The robots' start centres (m) for the scenario's layout; random layouts use the run seed.
/// Throws gs::Error when the robots cannot be placed inside the free region without overlap.
std::vector<Vec2> robot_start_positions(const Scenario& s);

class World {
 public:
  explicit World(const Scenario& scenario);
  /// A world whose robots start at `starts` (m) with velocities `velocities` (m/s, empty = at
  /// rest) instead of the scenario's layout: replays of recordings (the fit).
  World(const Scenario& scenario, const std::vector<Vec2>& starts, const std::vector<Vec2>& velocities);

  /// Lights mode: from now on light `mask` (0..255) instead of the program or the controller;
  /// -1 returns control to them. Takes effect at the end of the next step.
  void set_light_override(int mask) { light_override_ = mask; }

  /// Advances one step of scenario.physics.dt_s (see the file comment).
  void step();
  /// Advances one step like step(), but with the global force `u_N` (N, the same on every robot,
  /// Brownian noise added as usual) in place of the one the controller chose (force mode only).
  /// Throws gs::Error, without stepping, in lights mode or for a non-finite force.
  void step_with_force(Vec2 u_N);
  /// Lights mode: advances one step like step(), with light mask `mask` (0..255, bit 0 = N ...
  /// bit 7 = NW) lit during it in place of the controller's or the program's choice. Throws
  /// gs::Error, without stepping, in force mode or for a mask outside 0..255.
  void step_with_lights(int mask);

  const Scenario& scenario() const { return sc_; }
  long step_index() const { return step_; }
  double time_s() const { return double(step_) * sc_.physics.dt_s; }

  std::span<const Vec2> robot_positions() const { return pos_; }
  /// The robots' velocities after the last step, m/s (what the swarm's mean velocity averages).
  std::span<const Vec2> robot_velocities() const { return vel_; }
  /// rho_i of eq. (2) for every robot, 0 or 1.
  std::span<const std::uint8_t> contact_set() const { return rho_; }
  int n_contact() const { return n_contact_; }
  const Measurement& measurement() const { return meas_; }
  const Command& command() const { return cmd_; }
  /// Eq. (2) with the input u now applied, about the pivot (door) or the COM (free object), N m.
  double torque_input_Nm() const { return torque_input_; }
  /// Torque the robots' contact impulses delivered to the object in the last step, same point.
  double torque_contact_Nm() const { return torque_contact_; }
  /// Lights mode: the light mask applied at the end of this step (bit 0 = N ... bit 7 = NW);
  /// -1 in force mode.
  int light_mask() const { return light_mask_; }
  /// The torque reference point: the door's pivot or the object's COM (m).
  Vec2 torque_origin() const;

 private:
  void measure();
  void control();
  void advance(const Vec2* force_override, int mask_override);
  void apply_force(Vec2 u_N);
  void apply_lights(unsigned mask);

  Scenario sc_;
  Physics phys_;
  std::mt19937_64 rng_;
  long step_ = 0;
  std::vector<Vec2> pos_, vel_;
  std::vector<std::uint8_t> rho_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> on_object_;
  int n_contact_ = 0;
  Measurement meas_;
  Command cmd_;
  ControllerState ctrl_;
  double torque_input_ = 0.0, torque_contact_ = 0.0;
  // lights mode
  int light_mask_ = -1;
  int light_override_ = -1;
  std::mt19937_64 heading_rng_;
  kilobot::Lights lights_{};
  double drive_N_ = 0.0;  ///< drive force magnitude per robot, N
};

}  // namespace gs
