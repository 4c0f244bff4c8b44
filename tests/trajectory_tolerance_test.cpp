// SPDX-License-Identifier: MIT
// Tests of the tolerant CSV comparison (csv_tolerance.h) and of the door trajectory tolerances
// (door_trajectory.h): a one-float-ulp change of the start (the size of a libm difference) must
// pass them, real parameter changes must fail them. This keeps the justification of the
// tolerances a measurement, not a claim.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/scenario.h"
#include "core/world.h"
#include "tests/csv_tolerance.h"
#include "tests/door_trajectory.h"
#include "tests/golden_state.h"

namespace gs::tests {
namespace {

std::string work(const std::string& name) {
  const std::string d = std::string(GS_GOLDEN_WORK) + "/tolerance/" + name;
  make_dirs(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string p = work("csv") + "/" + name;
  write_file_atomic(p, text);
  return p;
}

TEST(CsvTolerance, WithinToleranceAndEqualTextPasses) {
  const auto e = write("e1.csv", "t_s,x_m,mode\n0,1.0,push\n0.5,2.0,push\n");
  const auto a = write("a1.csv", "t_s,x_m,mode\n0,1.0000005,push\n0.5,2.0,push\n");
  const auto r = compare_csv(e, a, {});
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_EQ(r.rows_compared, 2);
  EXPECT_EQ(r.worst_column, "x_m");
  EXPECT_NEAR(r.max_abs_diff.at("x_m"), 5e-7, 1e-12);
}

TEST(CsvTolerance, WorstCellIsNamedByColumnAndLine) {
  const auto e = write("e2.csv", "t_s,x_m,y_m\n0,1.0,5\n1,2.0,6\n2,3.0,7\n");
  const auto a = write("a2.csv", "t_s,x_m,y_m\n0,1.0,5.01\n1,2.5,6\n2,3.0,7\n");
  const auto r = compare_csv(e, a, {});
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.cells_out_of_tolerance, 2);
  EXPECT_EQ(r.worst_column, "x_m");
  EXPECT_EQ(r.worst_line, 3);
  EXPECT_DOUBLE_EQ(r.worst_actual, 2.5);
  EXPECT_NE(r.message.find(e + ":3 column 'x_m'"), std::string::npos) << r.message;
}

TEST(CsvTolerance, PerColumnToleranceSkipAndWindow) {
  const auto e = write("e3.csv", "t_s,x_m,n\n0,1.0,1\n1,2.0,2\n2,3.0,3\n");
  const auto a = write("a3.csv", "t_s,x_m,n\n0,1.05,9\n1,2.05,2\n2,4.0,3\n");
  CsvTolerance t;
  t.columns["x_m"] = {0.1, 0.0};
  t.skip = {"n"};
  t.window_column = "t_s";
  t.window_max = 1.0;
  const auto r = compare_csv(e, a, t);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_EQ(r.rows_compared, 2);
  t.window_max = 2.0;  // the third row is 1 m off
  EXPECT_FALSE(compare_csv(e, a, t).passed);
}

TEST(CsvTolerance, MissingColumnTextAndRowCountFail) {
  const auto e = write("e4.csv", "t_s,x_m,mode\n0,1,push\n1,2,push\n");
  const auto missing = write("a4.csv", "t_s,mode,extra\n0,push,1\n1,push,1\n");
  const auto r = compare_csv(e, missing, {});
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.message.find("missing from"), std::string::npos) << r.message;
  ASSERT_EQ(r.new_columns.size(), 1u);
  EXPECT_EQ(r.new_columns[0], "extra");
  const auto text = write("a5.csv", "t_s,x_m,mode\n0,1,push\n1,2,regather\n");
  const auto rt = compare_csv(e, text, {});
  EXPECT_FALSE(rt.passed);
  EXPECT_NE(rt.message.find("'regather', expected 'push'"), std::string::npos) << rt.message;
  const auto shorter = write("a6.csv", "t_s,x_m,mode\n0,1,push\n");
  EXPECT_FALSE(compare_csv(e, shorter, {}).passed);
}

TEST(CsvTolerance, UnreadableFileIsAnError) {
  const auto e = write("e7.csv", "t_s\n0\n");
  EXPECT_THROW(compare_csv(e, work("csv") + "/does_not_exist.csv", {}), gs::Error);
}

// The measurement behind door_trajectory.h's tolerances.
class DoorTolerance : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new std::string(write_door_trajectory(load_scenario("door"), work("reference")));
  }
  static void TearDownTestSuite() { delete reference_; }
  static bool passes(const Scenario& s, const std::string& name, std::string* why) {
    const std::string p = write_door_trajectory(s, work(name));
    const auto a = compare_csv(*reference_, p, approach_tolerance());
    const auto w = compare_csv(*reference_, p, whole_run_tolerance());
    *why = "approach: " + a.message + "\nwhole: " + w.message;
    return a.passed && w.passed;
  }
  static std::string* reference_;
};
std::string* DoorTolerance::reference_ = nullptr;

TEST_F(DoorTolerance, OneFloatUlpChangesOfTheStartPass) {
  std::string why;
  Scenario x0 = load_scenario("door");
  x0.robots.grid_x0_m = static_cast<double>(std::nextafter(static_cast<float>(x0.robots.grid_x0_m), 3.0f));
  EXPECT_TRUE(passes(x0, "ulp_x0", &why)) << why;
  Scenario th = load_scenario("door");
  th.object.theta_rad = static_cast<double>(std::nextafter(static_cast<float>(th.object.theta_rad), 3.0f));
  EXPECT_TRUE(passes(th, "ulp_theta", &why)) << why;
  Scenario pitch = load_scenario("door");
  pitch.robots.grid_pitch_m = static_cast<double>(std::nextafter(static_cast<float>(pitch.robots.grid_pitch_m), 1.0f));
  EXPECT_TRUE(passes(pitch, "ulp_pitch", &why)) << why;
}

TEST_F(DoorTolerance, ParameterChangesFail) {
  std::string why;
  Scenario kp = load_scenario("door");
  kp.controller.kp_N_per_m *= 1.001;  // 0.1 %
  EXPECT_FALSE(passes(kp, "kp", &why)) << "a 0.1 % gain change passed:\n" << why;
  Scenario c = load_scenario("door");
  c.controller.torque.C = 0.626;
  EXPECT_FALSE(passes(c, "C", &why)) << "C = 0.626 instead of 0.625 passed:\n" << why;
}

// A solver setting changes the post-contact trajectory by less than machine noise would (the
// measured 1.7e-3 m of the mean is inside the 1-ulp spread): the tolerant comparison cannot see it,
// and must not; the bit-exact state hash does.
TEST_F(DoorTolerance, SolverChangeIsCaughtByTheStateHashNotByTheTolerance) {
  std::string why;
  Scenario it = load_scenario("door");
  it.physics.velocity_iterations = 9;
  EXPECT_TRUE(passes(it, "iterations", &why)) << why;
  auto hash_at = [](const Scenario& s, long step) {
    World w(s);
    while (w.step_index() < step) w.step();
    return state_record(s.name, w).fnv1a64;
  };
  const Scenario door = load_scenario("door");
  EXPECT_EQ(hash_at(door, 60), hash_at(it, 60)) << "no contact yet: the solver setting should not matter";
  EXPECT_NE(hash_at(door, 120), hash_at(it, 120));
}

}  // namespace
}  // namespace gs::tests
