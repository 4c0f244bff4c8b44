// SPDX-License-Identifier: MIT
// Internal to fit/: stage 2, the object's ground friction from the windows in which the swarm
// pushes it, with the robot parameters held fixed (fit/README.md, "The fit", 2). The windows and
// their replay are fit/push_windows.h, the memo of replays fit/replay_cache.h, the start
// fit/friction_bracket.h; object_stage.cpp holds the Ceres fit and the friction's sd.
#pragma once

#include <map>

#include "fit/fit.h"
#include "fit/tracks.h"

namespace gs::fit::detail {

/// Replays the pushing windows of `rec` in the simulator at trial frictions (memoized, on
/// opt.jobs threads) and fits object.ground_friction with Ceres (numeric differences, Huber per
/// window, bounds) from a bracket of the cost (fit/friction_bracket.h); writes the value, its sd
/// or "not identifiable: ..." into res.calibration, and the replayed object displacements and
/// residuals into res. Needs the robot values of stage 1 and an object in `base` (a rectangle, or a door on its pivot).
void fit_object(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks, const FitOptions& opt,
                FitResult& res);

}  // namespace gs::fit::detail
