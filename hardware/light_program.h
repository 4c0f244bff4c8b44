// SPDX-License-Identifier: MIT
// LightProgram: an open-loop sequence of light masks, each held for a time, for calibration runs
// on the rig (`globalswarm validate SCENARIO --program "E:10 N:5 W:5 S:5" [--repeat K]`).
//
// Why it exists: the fit identifies the robots' speed and response time best from long straight
// runs that turn at known times, and the object's friction from pushes in one direction; a
// closed-loop controller gives neither on purpose. A program replaces the scenario's controller in
// `validate`, as kilobot.program_masks does in `run`.
//
// Text form: steps separated by blanks, each `LIGHTS:SECONDS`, LIGHTS one light name (N, NE, E,
// SE, S, SW, W, NW), several joined by `+` (`N+NE`), `off`, or a mask (`0x05`, `5`); SECONDS > 0.
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"

namespace gs::hardware {

struct ProgramStep {
  unsigned mask = 0;      ///< bit 0 = N ... bit 7 = NW
  double duration_s = 0;  ///< how long the step's lights stay on, s
};

struct LightProgram {
  std::vector<ProgramStep> steps;
  int repeat = 0;  ///< times the whole sequence runs; 0 = cycled until the run ends

  bool empty() const { return steps.empty(); }
  /// One pass through the steps, s.
  double period_s() const;
  /// The whole program (repeat x period), s; infinite when repeat = 0.
  double length_s() const;
  /// The mask lit at t_s seconds from the program's start (steps switch at their boundaries; a
  /// boundary within 1 us counts as reached, so frame times that round down still switch); 0
  /// once the program has ended.
  unsigned mask_at(double t_s) const;
};

/// Parses the text form (see the file comment); throws gs::Error naming the step (its number and
/// text) and what is wrong with it. `repeat` must be >= 0.
LightProgram parse_light_program(const std::string& text, int repeat = 0);

/// A scenario's kilobot.program_masks (each for program_period_s, cycled); empty when it has none.
LightProgram scenario_light_program(const KilobotDef& kilobot);

}  // namespace gs::hardware
