// SPDX-License-Identifier: MIT
// The summary's warnings of a finished `validate` run (hardware/validate.h).
#include <fmt/core.h>

#include <cmath>

#include "core/world.h"
#include "hardware/validate.h"

namespace gs::hardware {

long simulated_light_changes(const Scenario& sc, double span_s) {
  if (sc.physics.input != RobotInput::lights || !(span_s > 0)) return 0;
  Scenario s = sc;
  s.kilobot.program_masks.clear();
  World w(s);
  const long steps = std::lround(span_s / s.physics.dt_s);
  long changes = 0;
  int mask = w.light_mask();
  for (long k = 0; k < steps; ++k) {
    w.step();
    if (w.light_mask() != mask) {
      ++changes;
      mask = w.light_mask();
    }
  }
  return changes;
}

void add_summary_warnings(const Scenario& sc, ValidateResult& r) {
  constexpr double kQuietSpan_s = 10.0;
  if (r.open_loop || r.light_changes > 1 || r.tracker_span_s < kQuietSpan_s) return;
  const long sim = simulated_light_changes(sc, r.tracker_span_s);
  if (sim < 2) return;  // the controller keeps one light that long in the simulator too
  r.warnings.push_back(fmt::format(
      "the lights never changed in {:.1f} s of tracker time ({} frames, {} missing), while the scenario simulated "
      "for as long switches them {} times: check that the tracked robots move and that the rig is not running "
      "faster than this host answers (virtual-rig --speed; --lockstep)",
      r.tracker_span_s, r.frames, r.gaps, sim));
}

}  // namespace gs::hardware
