// SPDX-License-Identifier: MIT
// The scenarios and steps the golden tests cover, in one place.
//
// Why it exists: the frame, state and sheet goldens all name steps of the built-in scenarios;
// the choices (and why) are kept together so that a reviewer sees them at once. Steps are at
// dt = 1/60 s. "contact" is a few steps after the first step with n_contact > 0 (the tests check
// that the robots do touch the object there); "late" is well into the task but short enough that
// no scenario needs more than a couple of seconds of CPU. Kilobots move at about 1 cm/s, so the
// rig scenarios' steps are later.
#pragma once

#include <string>
#include <vector>

namespace gs::tests {

struct GoldenScenario {
  const char* name;        ///< built-in scenario name
  long contact_step;       ///< just after the first contact (no object: a middle step)
  long late_step;          ///< late in the (shortened) run
  bool has_object = true;  ///< false: nothing to touch; the middle frame is <name>_mid, not _contact
};

/// Every built-in scenario: the six of the paper's tasks and the two of the kilobot rig.
const std::vector<GoldenScenario>& golden_scenarios();

/// Steps of the state hashes (tests/golden/sim/states.toml), for every scenario.
const std::vector<long>& state_steps();

}  // namespace gs::tests
