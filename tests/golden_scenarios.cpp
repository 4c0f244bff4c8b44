// SPDX-License-Identifier: MIT
#include "tests/golden_scenarios.h"

namespace gs::tests {

const std::vector<GoldenScenario>& golden_scenarios() {
  // First contacts (n_contact > 0) at steps door 72, orientation 13, translation 19, line 33,
  // pose-naive 22, pose 88 (its swarm first goes round to the face it pushes), rig-door 529
  // (8.8 s); contact frames are 6-12 steps (0.1-0.2 s) later. Late = 10 s; rig-door 60 s (46 kilobots on the door,
  // turned 14°). kilobot has no object: its middle frame is at 15 s, its late one at the end of its 30 s run.
  static const std::vector<GoldenScenario> all = {
      {"door", 78, 600},       {"orientation", 20, 600}, {"translation", 25, 600},      {"line", 40, 600},
      {"pose-naive", 28, 600}, {"pose", 100, 600},       {"kilobot", 900, 1800, false}, {"rig-door", 540, 3600},
  };
  return all;
}

const std::vector<long>& state_steps() {
  static const std::vector<long> steps = {0, 60, 300};
  return steps;
}

}  // namespace gs::tests
