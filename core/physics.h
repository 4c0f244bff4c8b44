// SPDX-License-Identifier: MIT
// gs::Physics: the thin adapter around Box2D 2.4.1. Of the simulator, only physics.cpp and
// equalized_position_solver.cpp (the original's position correction) include <box2d/box2d.h>, so
// a move to Box2D v3 (ids instead of pointers, sub-stepping) touches those two files only. Two
// programs beside them include it too, on purpose: core_bench.cpp, which measures Box2D alone as
// the floor of the simulator's speed, and equalized_position_solver_cache_test.cpp, which drives
// the solver on a plain Box2D world; neither is part of the library.
//
// It builds the bodies of a Scenario in the original's creation order (walls, object, pivot,
// robots, as the original pages' source order has it; creation order is part of Box2D's
// determinism), steps them, and answers what the statistics need: positions, velocities, which
// bodies touch, and the impulses the robots' contacts delivered to the object in the last step.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/scenario.h"

namespace gs {

class Physics {
 public:
  /// Builds the world. robot_starts are the robots' initial centres (m).
  Physics(const Scenario& scenario, const std::vector<Vec2>& robot_starts);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  /// One Box2D step of scenario.physics.dt_s with its iteration counts; forces applied since the
  /// last step act during it and are cleared after it. Quasistatic objects lose their velocity
  /// before the step.
  void step();

  int robot_count() const;
  Vec2 robot_position(int i) const;  ///< m
  Vec2 robot_velocity(int i) const;  ///< m/s
  void set_robot_velocity(int i, Vec2 v_mps);
  void apply_robot_force(int i, Vec2 f_N);  ///< at the centre, waking the body
  double robot_mass_kg() const;

  bool has_object() const;
  /// Object centre of mass and major-axis angle (rad, unwrapped: Box2D's angle is continuous).
  Pose object_pose() const;

  /// Touching contacts of the last step: robot-robot pairs (i < j) and robots touching the object.
  void touching(std::vector<std::pair<int, int>>& robot_pairs, std::vector<int>& robots_on_object) const;
  /// Torque (N m, counter-clockwise) about `about` that the robots' contact impulses delivered to
  /// the object during the last step, as impulse / dt.
  double robot_contact_torque(Vec2 about) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gs
