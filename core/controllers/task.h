// SPDX-License-Identifier: MIT
// The controller of one step: from the measured statistics to the swarm's goal and the global input.
//
// Each step, control() turns a Measurement (what an overhead camera could give: swarm mean,
// variance, mean velocity, the object's pose) into a Command (the goal for the swarm mean, the
// force u applied to every robot, the current mode). It dispatches to the task of
// scenario.controller.type (tasks.h for §IV.a-d, pose.h for Alg. 1 and Alg. 2), then applies
// what every task shares: the variance hysteresis (controllers/hysteresis.h), which sends the
// swarm to a corner while it is spread out, and the PD law of eq. (4) (controllers/pd.h). The
// state lives in ControllerState, which the caller owns, so control() is a pure function of
// (scenario, measurement, state).
#pragma once

#include "core/controllers/command.h"
#include "core/scenario.h"

namespace gs {

/// One control step. Pure apart from `state`, which carries the task's memory.
Command control(const Scenario& scenario, const Measurement& m, ControllerState& state);

}  // namespace gs
