// SPDX-License-Identifier: MIT
// The `pose` preset's controller (Alg. 2 steered, controllers/pose_steered.h) on four goal poses,
// one in each quadrant of the workspace, from the preset's start without noise: each goal must be
// held (within 1 m per world axis and 5 deg for 30 s, core/outcome.h). The goals are four of the
// pose benchmark's (core/sweep/examples/pose_benchmark.toml), chosen among the quicker ones so that
// the test stays short (about 500 s simulated in all; runs stop once the goal is held).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/run.h"

namespace gs {
namespace {

struct Goal {
  const char* quadrant;
  double x_m, y_m, theta_rad;
  double max_time_s;  // measured time to goal plus a margin of about 60 %
};

class PoseGoals : public testing::TestWithParam<Goal> {};

std::string set(const char* key, double v) {  // every digit, so that the goal is the benchmark's
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s=%.17g", key, v);
  return buf;
}

TEST_P(PoseGoals, HeldFromThePresetsStart) {
  const Goal g = GetParam();
  Scenario s = load_scenario("pose", {set("controller.pose.x_m", g.x_m), set("controller.pose.y_m", g.y_m),
                                      set("controller.pose.theta_rad", g.theta_rad), "noise.brownian_force_N=0",
                                      "run.duration_s=600", "run.stop_when_decided=true"});
  RunOptions o;
  o.quiet = true;
  const auto outcome = run_scenario(s, o).summary["outcome"];
  ASSERT_TRUE(outcome["held"].get<bool>())
      << g.quadrant << ": failure " << outcome["failure"].dump() << ", final dx " << outcome["final_dx_m"] << " m, dy "
      << outcome["final_dy_m"] << " m, angle " << outcome["final_angle_error_deg"] << " deg";
  EXPECT_LT(outcome["time_to_goal_s"].get<double>(), g.max_time_s);
  EXPECT_LT(std::abs(outcome["final_dx_m"].get<double>()), 1.0);
  EXPECT_LT(std::abs(outcome["final_dy_m"].get<double>()), 1.0);
  EXPECT_LT(std::abs(outcome["final_angle_error_deg"].get<double>()), 5.0);
}

// Benchmark goals 13, 22, 8 and 18 (measured times to goal 56, 71, 95 and 135 s).
INSTANTIATE_TEST_SUITE_P(
    OnePerQuadrant, PoseGoals,
    testing::Values(Goal{"south-west", 28.952441360644283, 18.154258214219283, 1.6559016694248474, 90},
                    Goal{"north-west", 28.814380229062657, 24.21105448712594, 1.1778502189434106, 115},
                    Goal{"south-east", 53.353883515060126, 8.879161490218031, 1.7848246797737681, 150},
                    Goal{"north-east", 48.258944683790325, 22.21709763883155, 0.8146008690446517, 215}),
    [](const testing::TestParamInfo<Goal>& i) {
      std::string n = i.param.quadrant;
      n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
      return n;
    });

}  // namespace
}  // namespace gs
