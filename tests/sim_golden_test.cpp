// SPDX-License-Identifier: MIT
// Simulation goldens (label golden, CPU): for each built-in scenario, the FNV-1a hash of the robot
// and object states at steps 0, 60 and 300 (tests/golden/sim/states.toml; see golden_state.h),
// checked after a determinism check within this process (two Worlds from the same scenario must
// agree bit for bit at every checked step, the baseline aside).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/scenario.h"
#include "core/world.h"
#include "tests/golden_scenarios.h"
#include "tests/golden_state.h"

namespace gs::tests {
namespace {

std::vector<StateRecord> states_of(const std::string& name) {
  const Scenario s = load_scenario(name);
  World w(s);
  std::vector<StateRecord> out;
  const long last = state_steps().back();
  for (long k = 0;; ++k) {
    if (std::find(state_steps().begin(), state_steps().end(), w.step_index()) != state_steps().end())
      out.push_back(state_record(name, w));
    if (k == last) break;
    w.step();
  }
  return out;
}

class SimGolden : public ::testing::TestWithParam<GoldenScenario> {};

TEST_P(SimGolden, StateHashes) {
  const std::string name = GetParam().name;
  const auto first = states_of(name);
  const auto second = states_of(name);
  ASSERT_EQ(first.size(), state_steps().size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].step, state_steps()[i]);
    EXPECT_EQ(first[i].fnv1a64, second[i].fnv1a64)
        << name << " is not deterministic within one process at step " << first[i].step;
  }
  // The run does something by the last step: the swarm mean has moved by more than a robot radius.
  EXPECT_GT(std::hypot(first.back().mean_x_m - first.front().mean_x_m, first.back().mean_y_m - first.front().mean_y_m),
            load_scenario(name).robots.radius_m)
      << name;
  const auto r = check_states(golden_dir() + "/sim/states.toml", first, update_golden_requested());
  EXPECT_TRUE(r.passed) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SimGolden, ::testing::ValuesIn(golden_scenarios()), [](const auto& info) {
  std::string n = info.param.name;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

TEST(SimGoldenCoverage, EveryCoveredScenarioIsBuiltIn) {
  for (const auto& g : golden_scenarios()) {
    const bool found = std::any_of(builtin_scenarios().begin(), builtin_scenarios().end(),
                                   [&](const BuiltinScenario& b) { return std::string(b.name) == g.name; });
    EXPECT_TRUE(found) << g.name << " is no longer a built-in scenario: update tests/golden_scenarios.cpp";
  }
  // ... and every built-in scenario has its goldens (frames and states).
  for (const BuiltinScenario& b : builtin_scenarios()) {
    const bool covered = std::any_of(golden_scenarios().begin(), golden_scenarios().end(),
                                     [&](const GoldenScenario& g) { return std::string(b.name) == g.name; });
    EXPECT_TRUE(covered) << "built-in scenario " << b.name
                         << " has no goldens: add it to tests/golden_scenarios.cpp and tests/CMakeLists.txt";
  }
}

}  // namespace
}  // namespace gs::tests
