// SPDX-License-Identifier: MIT
// Trajectory golden (label golden, CPU): 2 s of the door scenario against
// tests/golden/sim/door_2s_trajectory.csv, with the tolerances of door_trajectory.h (which survive
// libm differences between machines). On failure the actual CSV is kept under
// <build>/golden-out/sim/ and the worst column and row are named.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/scenario.h"
#include "tests/door_trajectory.h"
#include "tests/golden_state.h"

namespace gs::tests {
namespace {

TEST(TrajectoryGolden, Door2s) {
  const std::string baseline = golden_dir() + "/sim/door_2s_trajectory.csv";
  const std::string actual = write_door_trajectory(load_scenario("door"), std::string(GS_GOLDEN_WORK) + "/door_2s");
  if (update_golden_requested()) {
    const std::string text = read_file(actual);
    make_dirs(golden_dir() + "/sim");
    if (!std::filesystem::exists(baseline) || read_file(baseline) != text) write_file_atomic(baseline, text);
    SUCCEED() << "updated " << baseline;
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(baseline))
      << baseline << " is missing; create it with GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden";
  const auto approach = compare_csv(baseline, actual, approach_tolerance());
  const auto whole = compare_csv(baseline, actual, whole_run_tolerance());
  EXPECT_GT(approach.rows_compared, 60);
  EXPECT_EQ(whole.rows_compared, 121);
  if (!approach.passed || !whole.passed) {
    const std::string kept = std::string(GS_GOLDEN_OUT) + "/sim/door_2s_trajectory.actual.csv";
    make_dirs(std::string(GS_GOLDEN_OUT) + "/sim");
    write_file_atomic(kept, read_file(actual));
    ADD_FAILURE() << "actual trajectory kept as " << kept << "\napproach window (t <= 1.15 s): " << approach.message
                  << "\nwhole run: " << whole.message
                  << "\nIf the change is intended: GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden, review, commit.";
  }
  RecordProperty("approach_worst", approach.message);
  RecordProperty("whole_worst", whole.message);
}

}  // namespace
}  // namespace gs::tests
