// SPDX-License-Identifier: MIT
// Hand-built inputs for the controllers' unit tests, shared by their test files: the tests build
// small states inline, next to their assertions, from these two builders. Test code only.
#pragma once

#include "core/controllers/command.h"
#include "core/scenario.h"

namespace gs::controller_testing {

/// A measurement of an object at `object` and a swarm whose mean is `mean` (m), with the given
/// variances along x and y (m^2) and no covariance.
inline Measurement meas(Pose object, Vec2 mean, double var_x_m2 = 1.0, double var_y_m2 = 1.0) {
  Measurement m;
  m.has_object = true;
  m.object = object;
  m.swarm.mean_m = mean;
  m.swarm.var_x_m2 = var_x_m2;
  m.swarm.var_y_m2 = var_y_m2;
  return m;
}

/// [controller.pose] with the goal pose (x, y in m, the major axis theta in rad) and `variant`,
/// every other setting at its default.
inline PoseDef pose_goal(PoseVariant variant, double x_m, double y_m, double theta_rad) {
  PoseDef c;
  c.variant = variant;
  c.x_m = x_m;
  c.y_m = y_m;
  c.theta_rad = theta_rad;
  return c;
}

}  // namespace gs::controller_testing
