// SPDX-License-Identifier: MIT
// Hysteresis variance control ("regather", as the original simulations did it, after the paper's
// ref. [1]):
// enter when either variance exceeds var_max or on the task's extra trigger; leave when both
// variances are below var_min. While regathering, the swarm's goal is a corner of the workspace:
// the walls squeeze the swarm together there.
#pragma once

namespace gs {

/// Next regather flag. `extra_trigger`: a task-specific reason to regather (the door task's
/// "the mean reached its goal", i.e. the swarm flowed past the door).
inline bool next_regather(bool regathering, double var_x_m2, double var_y_m2, double var_max_m2, double var_min_m2,
                          bool extra_trigger) {
  if (regathering) return !(var_x_m2 < var_min_m2 && var_y_m2 < var_min_m2);
  return var_x_m2 > var_max_m2 || var_y_m2 > var_max_m2 || extra_trigger;
}

}  // namespace gs
