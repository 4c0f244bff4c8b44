// SPDX-License-Identifier: MIT
// The core side of build_scene(): the scene geometry from a Scenario, and the records of a
// live World, converted exactly as the saved files hold them.
#pragma once

#include <vector>

#include "core/run.h"
#include "core/scenario.h"
#include "core/world.h"
#include "render/run_scene.h"

namespace gs::render {

/// The constant part of every frame of a run of `scenario`.
SceneGeometry scene_geometry(const gs::Scenario& scenario);

/// A trajectory row as a FrameRecord (NaN target angle and has_line = false become "none",
/// as the empty cells of trajectory.csv do).
FrameRecord frame_record(const gs::TrajectoryRow& row);

/// The robots of a live world with their contact flags rho_i.
std::vector<RobotSample> robot_samples(const gs::World& world);

}  // namespace gs::render
