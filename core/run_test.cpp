// SPDX-License-Identifier: MIT
// Whole runs: files, determinism, and the paper's claims on the built-in scenarios.
#include "core/run.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/csv.h"

namespace gs {
namespace {

std::string tmp_dir(const std::string& name) {
  auto d = std::filesystem::path(testing::TempDir()) / ("gs_run_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

double door_rotation_deg(double C, double duration_s) {
  Scenario s = load_scenario("door", {"controller.torque.C=" + std::to_string(C)});
  s.run.duration_s = duration_s;
  RunOptions o;
  o.quiet = true;
  return run_scenario(s, o).summary["outcome"]["rotation_deg"].get<double>();
}

TEST(Run, WritesItsFilesWithUnitsInTheHeader) {
  const std::string dir = tmp_dir("files");
  Scenario s = load_scenario("door", {"run.duration_s=0.5"});
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  run_scenario(s, o);
  CsvReader t(dir + "/trajectory.csv");
  for (const char* c : {"step", "t_s", "mode", "object_x_m", "object_y_m", "object_theta_rad", "mean_x_m", "mean_y_m",
                        "var_x_m2", "var_y_m2", "cov_xy_m2", "goal_x_m", "goal_y_m", "u_x_N", "u_y_N", "n_contact",
                        "torque_input_Nm", "torque_contact_Nm"})
    EXPECT_GE(t.find(c), 0) << c;
  long rows = 0;
  while (t.next()) ++rows;
  EXPECT_EQ(rows, 31);  // steps 0..30
  CsvReader r(dir + "/robots.csv");
  r.require("rho");
  long robots = 0;
  while (r.next()) ++robots;
  EXPECT_EQ(robots, 144 * 4);  // steps 0, 10, 20, 30
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  // The resolved scenario reproduces the run bit for bit.
  const std::string again = tmp_dir("files_again");
  o.out_dir = again;
  run_scenario(load_scenario_file(dir + "/scenario.toml"), o);
  EXPECT_EQ(read_file(dir + "/trajectory.csv"), read_file(again + "/trajectory.csv"));
  EXPECT_EQ(read_file(dir + "/robots.csv"), read_file(again + "/robots.csv"));
}

TEST(Run, SameSeedGivesIdenticalFilesWithNoiseAndRandomStart) {
  std::vector<std::string> sets{
      "run.duration_s=3",  "noise.brownian_force_N=5", "robots.layout=random", "robots.box_x0_m=1",
      "robots.box_x1_m=9", "robots.box_y0_m=12",       "robots.box_y1_m=20",   "run.seed=42"};
  RunOptions o;
  o.quiet = true;
  const std::string a = tmp_dir("det_a"), b = tmp_dir("det_b"), c = tmp_dir("det_c");
  o.out_dir = a;
  run_scenario(load_scenario("door", sets), o);
  o.out_dir = b;
  run_scenario(load_scenario("door", sets), o);
  EXPECT_EQ(read_file(a + "/trajectory.csv"), read_file(b + "/trajectory.csv"));
  EXPECT_EQ(read_file(a + "/robots.csv"), read_file(b + "/robots.csv"));
  sets.back() = "run.seed=43";
  o.out_dir = c;
  run_scenario(load_scenario("door", sets), o);
  EXPECT_NE(read_file(a + "/robots.csv"), read_file(c + "/robots.csv"));
}

// The paper's central torque result (§IV.a, Fig. 2): pushing at C = 5/8 L or L/2 turns the door
// faster than pushing at the tip, C = L, where half the swarm flows past.
TEST(Claims, DoorTurnsAtLeastTwiceAsFarAtFiveEighthsAndHalfAsAtTheTip) {
  const double tip = door_rotation_deg(1.0, 10.0);
  const double five_eighths = door_rotation_deg(0.625, 10.0);
  const double half = door_rotation_deg(0.5, 10.0);
  EXPECT_GE(five_eighths, 2 * tip) << "C=5/8 L " << five_eighths << " deg, C=L " << tip << " deg";
  EXPECT_GE(half, 2 * tip) << "C=L/2 " << half << " deg, C=L " << tip << " deg";
  // The original door page re-run under its own engine, 9 runs with C perturbed by 1e-12 m, gives
  // at 10 s: C = L 17.6-21.5 deg, C = 5/8 L 75.8-79.2 deg, C = L/2 89.8-90.7 deg. Ours must be of
  // the same size.
  EXPECT_GT(tip, 5.0);
  EXPECT_LT(tip, 40.0);
  EXPECT_GT(five_eighths, 55.0);
  EXPECT_GT(half, 55.0);
}

RunResult run_preset(const std::string& name, std::vector<std::string> sets = {}) {
  RunOptions o;
  o.quiet = true;
  o.keep_rows = true;
  return run_scenario(load_scenario(name, sets), o);
}

// Orientation (§IV.b): every scheduled target is reached within 2 degrees.
TEST(Claims, OrientationReachesEveryTarget) {
  RunResult r = run_preset("orientation");
  const auto& targets = r.summary["outcome"]["targets"];
  ASSERT_EQ(targets.size(), 4u);
  for (const auto& t : targets) EXPECT_FALSE(t["reached_s"].is_null()) << t.dump();
}

// Translation (§IV.c, Fig. 4): from every start angle of Fig. 4 the object advances by more than
// 15 m and, once it has moved 10 m, |dtheta| stays below 4 degrees (the original runs' worst: 3.28).
TEST(Claims, TranslationHoldsTheAngleWhileAdvancing) {
  for (double start_deg : {60.0, 75.0, 90.0, 105.0, 120.0}) {
    RunResult r = run_preset("translation", {"object.theta_rad=" + std::to_string(rad(start_deg))});
    const auto& o = r.summary["outcome"];
    EXPECT_GT(o["advance_m"].get<double>(), 15.0) << start_deg;
    EXPECT_LT(o["max_abs_dtheta_after_10m_deg"].get<double>(), 4.0) << start_deg;
    EXPECT_LT(o["final_abs_dtheta_deg"].get<double>(), 4.0) << start_deg;
  }
}

// Line following (§IV.d, Fig. 5): the COM reaches the line within 1.5 m with the long axis within
// 10 degrees of perpendicular.
TEST(Claims, LineFollowingReachesTheLine) {
  RunResult r = run_preset("line");
  const auto& o = r.summary["outcome"];
  EXPECT_TRUE(o["reached"].get<bool>()) << o.dump();
  EXPECT_LT(o["final_distance_to_line_m"].get<double>(), 1.5) << o.dump();
  EXPECT_LT(o["final_angle_error_deg"].get<double>(), 10.0) << o.dump();
}

// Pose control (§IV.e, Alg. 2, Figs. 8-9): the object reaches the goal pose (40, 22) m, 60 deg,
// and stays there: COM within 1.5 m and axis within 10 deg (OutcomeTolerances), and the task's
// own stop (COM within 1 m per axis, axis within 5 deg) is reached well before the end.
TEST(Claims, PoseControlReachesTheGoalPose) {
  RunResult r = run_preset("pose");
  const auto& o = r.summary["outcome"];
  EXPECT_TRUE(o["reached"].get<bool>()) << o.dump();
  EXPECT_LT(o["final_position_error_m"].get<double>(), 1.5) << o.dump();
  EXPECT_LT(o["final_angle_error_deg"].get<double>(), 10.0) << o.dump();
  EXPECT_GT(o["time_in_mode_s"]["done"].get<double>(), 60.0) << o.dump();
}

}  // namespace
}  // namespace gs
