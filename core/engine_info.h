// SPDX-License-Identifier: MIT
// The version of the physics engine the simulator is built on.
//
// Why it exists: reports state the software a run was made with, but Box2D's header stays inside
// core (physics.h keeps <box2d/box2d.h> out of every other module, so that a move to another
// engine version touches core alone). This is the one question about the engine that other
// modules ask.
#pragma once

#include <string>

namespace gs {

/// The Box2D version the library was built against, "MAJOR.MINOR.REVISION" (e.g. "2.4.1").
std::string physics_engine_version();

}  // namespace gs
