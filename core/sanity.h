// SPDX-License-Identifier: MIT
// The simulation's watch on itself: NaN or infinity in a body's state, and bodies that left
// the workspace, stop a run with one clear gs::Error instead of writing garbage.
//
// Why it exists: Box2D does not report instability. A gain that is too high, a time step that is
// too long or a pile-up pressed through a wall gives NaN positions or bodies flying through the
// walls, and every row written after that is garbage. World calls check_world() after
// every step; the error names the step, the simulated time, the body and the offending value,
// and, because the run's files are only committed at the end, nothing is written under a final
// name.
//
// "Left the workspace": the walls' inner faces are at wall_inset_m from each edge; a robot
// whose centre is more than one robot diameter beyond a face (it is then wholly inside the 4 m
// thick wall or past it), or an object whose centre is more than half its minor-axis width
// beyond one, has escaped. Metres, as everywhere: the project maps 1 m to 1 Box2D unit.
#pragma once

#include <span>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/geometry.h"
#include "core/scenario.h"

namespace gs {

class World;

/// What check_bodies() throws: a gs::Error whose step and body are also fields, so that a library
/// caller (the Python binding's gs.SimulationError) need not parse the message.
class SimulationError : public Error {
 public:
  SimulationError(const std::string& what, long step, std::string body)
      : Error(what), step_(step), body_(std::move(body)) {}
  long step() const { return step_; }
  /// "robot 12", "object", "swarm" or "controller".
  const std::string& body() const { return body_; }

 private:
  long step_;
  std::string body_;
};

/// One moment of a simulation, as plain numbers, so that tests can inject bad values.
struct BodyStates {
  long step = 0;
  double t_s = 0.0;
  std::span<const Vec2> robot_positions_m;
  bool has_object = false;
  Pose object;
  Vec2 mean_velocity_mps;  ///< the swarm's mean velocity (a NaN in any robot's velocity shows here)
  Vec2 u_N;                ///< the global input
};

/// How far beyond a wall's inner face a robot centre may be before it counts as escaped, m.
double robot_escape_margin_m(const Scenario& s);
/// The same for the object's centre, m.
double object_escape_margin_m(const Scenario& s);

/// Throws gs::SimulationError "step N (t = T s): BODY: WHAT" for the first NaN/infinite value or escaped
/// body found; returns normally otherwise.
void check_bodies(const Scenario& s, const BodyStates& b);
/// check_bodies() on the world's current state.
void check_world(const World& w);

}  // namespace gs
