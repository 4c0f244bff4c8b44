// SPDX-License-Identifier: MIT
// The position correction of Box2dWeb 2.1a, the engine of the original simulations, run on a
// Box2D 2.4.1 world. Part of the Box2D adapter: only physics.cpp includes this header.
//
// Why it exists. Both engines end a step by pushing overlapping bodies apart (Baumgarte
// position correction, the same constants in both). Box2D 2.4.1 shares each correction by inverse mass, so a
// 4,000 kg object hardly moves when a 0.13 kg robot overlaps it. Box2dWeb 2.1a shares it with
// "equalized" masses: every dynamic body counts as mass 1 (m * invMass) and inertia I / m
// (m * invI), so the object moves as far as the robot. In the original's overdamped pushing every
// robot re-enters the object by h^2 u / m (about 3 cm at u = 14 N) each step, so most of the
// object's motion in the original comes from this correction and does not depend on its mass.
// With 2.4.1's rule the objects move about 30 times more slowly at the original's density; with
// this one they move as the original pages do when re-run under Box2dWeb 2.1a, at that density.
//
// How. Physics steps Box2D with no position iterations of its own, then calls
// EqualizedPositionSolver::solve(): up to `iterations` Gauss-Seidel sweeps over the touching
// contacts (the manifolds of that step, with 2.4.1's contact geometry) and the revolute joints
// (2.4.1's point constraint, real masses, as in both engines), stopping when every contact is
// within 1.5 linear slops (2.1a's test) and every joint within one. Corrected bodies get their
// new transforms through SetTransform. Differences from 2.1a that remain: the order of the contacts
// (the world's list, not the islands'), one stop test for the whole world rather than one per
// island, and no sleeping (Box2D puts islands to sleep only after its own position iterations).
//
// The solver numbers the world's bodies (a hash map from body to index, which the contacts are
// looked up in) and collects its hinges once, at construction, rather than every step: Physics
// never adds or removes a body after building the world.
#pragma once

#include <memory>

class b2World;

namespace gs::detail {

/// The pass for one world. Construct it after the world's last body and joint are created; it
/// stays valid while no body or joint is created or destroyed and no body's type, mass or
/// inertia changes (it checks the body and joint counts and re-indexes if they changed).
class EqualizedPositionSolver {
 public:
  explicit EqualizedPositionSolver(b2World& world);
  ~EqualizedPositionSolver();
  EqualizedPositionSolver(const EqualizedPositionSolver&) = delete;
  EqualizedPositionSolver& operator=(const EqualizedPositionSolver&) = delete;

  /// Runs the 2.1a position correction on `world` (the one given at construction) after a Box2D
  /// Step taken with zero position iterations. iterations: the scenario's position iterations
  /// (typically 10). Returns the number of sweeps made (1..iterations), or 0 when there was
  /// nothing to correct.
  int solve(b2World& world, int iterations);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The same pass with an index built for this call only: bit-identical to
/// EqualizedPositionSolver::solve, for a world stepped once or changing between steps.
int solve_equalized_positions(b2World& world, int iterations);

}  // namespace gs::detail
