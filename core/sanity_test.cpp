// SPDX-License-Identifier: MIT
// The simulation's watch on itself (core/sanity.h): injected NaN, infinity and escaped bodies
// are caught with step, time, body and value; a run that blows up commits no output file.
#include "core/sanity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run.h"
#include "core/world.h"

namespace gs {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Scenario door() { return load_scenario("door"); }

std::string message(const Scenario& s, const BodyStates& b) {
  try {
    check_bodies(s, b);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

BodyStates states(const std::vector<Vec2>& robots) {
  static std::vector<Vec2> keep;
  keep = robots;
  BodyStates b;
  b.step = 42;
  b.t_s = 0.7;
  b.robot_positions_m = keep;
  b.has_object = true;
  b.object = {18.0, 6.0, 1.5};
  return b;
}

void expect_has(const std::string& m, std::initializer_list<const char*> parts) {
  ASSERT_FALSE(m.empty()) << "no error";
  for (const char* p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
}

TEST(Sanity, HealthyStatePasses) {
  const Scenario s = door();
  EXPECT_EQ(message(s, states({{2.0, 16.0}, {0.25, 0.25}, {37.1, 20.8}})), "");
  // Pressed into a wall by up to one diameter (0.4 m) is still allowed.
  EXPECT_EQ(message(s, states({{0.2 - 0.39, 10.0}})), "");
}

TEST(Sanity, InjectedNaNAndInfinityAreCaught) {
  const Scenario s = door();
  expect_has(message(s, states({{2.0, 16.0}, {kNaN, 3.0}})),
             {"step 42", "t = 0.7 s", "robot 1", "position is not finite", "nan"});
  expect_has(message(s, states({{kInf, 3.0}})), {"robot 0", "not finite", "inf"});
  BodyStates b = states({{2.0, 16.0}});
  b.object.theta_rad = kNaN;
  expect_has(message(s, b), {"step 42", "object", "pose is not finite", "theta nan"});
  b = states({{2.0, 16.0}});
  b.mean_velocity_mps = {0.0, -kInf};
  expect_has(message(s, b), {"swarm", "mean velocity is not finite", "-inf"});
  b = states({{2.0, 16.0}});
  b.u_N = {kNaN, 0.0};
  expect_has(message(s, b), {"controller", "input u is not finite"});
}

// The step and the body are fields too (a library caller reads them without parsing).
TEST(Sanity, ErrorCarriesStepAndBody) {
  try {
    check_bodies(door(), states({{2.0, 16.0}, {kNaN, 3.0}}));
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.step(), 42);
    EXPECT_EQ(e.body(), "robot 1");
  }
  BodyStates b = states({{2.0, 16.0}});
  b.object = {18.0, 25.0, 0.0};
  try {
    check_bodies(door(), b);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.body(), "object");
  }
}

TEST(Sanity, EscapedBodiesAreCaught) {
  const Scenario s = door();  // free region [0.2, 37.13] x [0.2, 20.8] m, robot radius 0.2 m
  EXPECT_DOUBLE_EQ(robot_escape_margin_m(s), 0.4);
  expect_has(message(s, states({{2.0, 16.0}, {2.0, 16.0}, {-0.3, 10.0}})),
             {"step 42", "robot 2", "left the workspace", "(-0.3, 10) m", "0.5 m beyond", "one robot diameter"});
  expect_has(message(s, states({{20.0, 21.3}})), {"robot 0", "left the workspace"});
  BodyStates b = states({{2.0, 16.0}});
  b.object = {18.0, 25.0, 0.0};
  expect_has(message(s, b), {"object", "left the workspace", "(18, 25) m"});
}

TEST(Sanity, WorldStartStateIsSane) {
  for (const char* name : {"door", "line", "kilobot", "rig-door"}) {
    World w(load_scenario(name));
    EXPECT_NO_THROW(check_world(w)) << name;
  }
}

// A swarm driven with an absurd gain into the wall, without continuous collision, is pushed
// through it: the run stops with the watch's error and no output file gets a final name.
TEST(Sanity, RunThatBlowsUpCommitsNothing) {
  Scenario s =
      load_scenario("door", {"controller.type=mean", "controller.mean.goal_x_m=-1000", "controller.mean.goal_y_m=10",
                             "controller.kp_N_per_m=1000000", "controller.kd_N_s_per_m=0",
                             "controller.hysteresis.enabled=false", "physics.continuous=false", "run.duration_s=5"});
  const std::string dir = (fs::path(testing::TempDir()) / ("gs_blowup_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomic(dir + "/summary.json", "{\"from\": \"an earlier run\"}\n");
  RunOptions opt;
  opt.out_dir = dir;
  opt.quiet = true;
  std::string what;
  try {
    run_scenario(s, opt);
  } catch (const Error& e) {
    what = e.what();
  }
  ASSERT_FALSE(what.empty()) << "the run did not blow up";
  EXPECT_NE(what.find("left the workspace"), std::string::npos) << what;
  EXPECT_NE(what.find("step "), std::string::npos) << what;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << "left behind: " << (left.empty() ? "" : left[0]);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gs
