// SPDX-License-Identifier: MIT
// Scenes of a live run at chosen steps, built exactly as `globalswarm run --frames` builds them.
//
// Why it exists: the frame and sheet goldens must test the path users see. LiveFrameObserver
// (render/live_frames.h) turns each step into frame_record(trajectory_row(world)) plus
// robot_samples(world), feeds the trails every step and calls build_scene(); SceneCapture does the
// same as a RunObserver of run_scenario(), but keeps the scenes of the chosen steps in memory
// instead of writing PNGs. The run is cut at the last chosen step, so a test pays only for the
// steps it needs.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/run.h"
#include "core/scenario.h"
#include "render/run_scene.h"
#include "render/scene.h"

namespace gs::tests {

struct CapturedScene {
  long step = 0;
  double t_s = 0.0;
  long n_contact = 0;
  std::string mode;
  render::Scene scene;
};

/// Runs `scenario` (its duration cut to the last of `steps`) and returns the scene of every step
/// in `steps`, in step order. Throws gs::Error for an empty list or a negative step.
std::vector<CapturedScene> capture_scenes(gs::Scenario scenario, std::vector<long> steps);

/// The step nearest to t_s at the scenario's dt.
long step_at(const gs::Scenario& scenario, double t_s);

}  // namespace gs::tests
