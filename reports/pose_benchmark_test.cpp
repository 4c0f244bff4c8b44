// SPDX-License-Identifier: MIT
// The pose benchmark in the report: a small sweep run here (4 short runs) read back, the table
// from hand-written runs.csv files against values worked out by hand, the errors for bad folders,
// and the report's own subset of the benchmark's goals.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/sweep/sweep.h"
#include "core/sweep/sweep_def.h"
#include "reports/plot/render.h"
#include "reports/pose_benchmark.h"

namespace gs::reports {
namespace {

namespace fs = std::filesystem;

constexpr double kHalfPi = 1.5707963267948966;

std::string temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

/// A benchmark sweep of 4 short runs, run once: two goals (the start pose itself, held from the
/// start, and one 30 m away that 40 s cannot reach and hold) x two noise levels.
const std::string& small_sweep() {
  static const std::string dir = [] {
    const std::string root = temp_dir("gs_pose_benchmark_sweep");
    write_file_atomic(root + "/small.toml", R"([sweep]
name = "pose_small"
scenario = "pose"
overrides = ["run.duration_s=40", "run.stop_when_decided=true"]
seed = 2016

[[parameter]]
keys = ["controller.pose.x_m", "controller.pose.y_m", "controller.pose.theta_rad"]
values = [[10.0, 22.0, 1.5707963267948966], [40.0, 22.0, 1.5707963267948966]]

[[parameter]]
key = "noise.brownian_force_N"
values = [0.0, 20.0]

[outputs]
summary = ["outcome.held", "outcome.time_to_goal_s", "outcome.final_dx_m", "outcome.final_dy_m",
           "outcome.final_angle_error_deg", "outcome.failure_wall", "outcome.failure_split",
           "outcome.failure_timeout", "simulated_s"]
)");
    sweep::SweepOptions o;
    o.out_dir = root + "/pose_small";
    o.jobs = 2;
    o.quiet = true;
    sweep::run_sweep_file(root + "/small.toml", o);
    return o.out_dir;
  }();
  return dir;
}

TEST(PoseBenchmark, ReadsASweepItRan) {
  const PoseBenchmarkSet set = read_pose_benchmark_sweep(small_sweep());
  EXPECT_EQ(set.controller.rfind("pose, variant \"", 0), 0u) << set.controller;
  EXPECT_EQ(set.source, small_sweep());
  EXPECT_NEAR(set.width_m, 74.6667, 1e-3);
  EXPECT_EQ(set.height_m, 42.0);
  EXPECT_EQ(set.object_length_m, 12.0);
  EXPECT_EQ(set.duration_s, 40.0);
  ASSERT_EQ(set.runs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const PoseBenchmarkRun& r = set.runs[i];
    SCOPED_TRACE(i);
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.goal.x_m, i < 2 ? 10.0 : 40.0);
    EXPECT_EQ(r.goal.theta_rad, kHalfPi);
    EXPECT_EQ(r.noise_N, i % 2 ? 20.0 : 0.0);
    // The start is the preset's (no start parameter).
    EXPECT_EQ(r.start.x_m, 10.0);
    EXPECT_EQ(r.start.y_m, 22.0);
    // At its goal from the start: held at t = 0, the run stopped 30 s later. 30 m away: not held
    // within 40 s, with a cause.
    EXPECT_EQ(r.held, i < 2);
    if (r.held) {
      EXPECT_EQ(r.time_to_goal_s, 0.0);
      EXPECT_NEAR(r.simulated_s, 30.0, 0.05);
      EXPECT_TRUE(r.failure.empty());
    } else {
      EXPECT_TRUE(r.failure == "wall" || r.failure == "split" || r.failure == "timeout") << r.failure;
      EXPECT_NEAR(r.simulated_s, 40.0, 0.05);
    }
  }
  // One start, two noise levels: a row per level and one over all runs.
  const nlohmann::json rows = pose_benchmark_table({set}, 0.95);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["noise_N"], 0.0);
  EXPECT_EQ(rows[1]["noise_N"], 20.0);
  EXPECT_EQ(rows[2]["noise_N"], "every level");
  EXPECT_EQ(rows[0]["start"], "the preset's (10.0 m, 22.0 m, 90°)");
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(rows[i]["runs"], 2);
    EXPECT_EQ(rows[i]["held"], 1);
    // Wilson's interval of 1 of 2 at 95 %: 0.5 ± 0.4055.
    EXPECT_NEAR(rows[i]["success"]["lo"].get<double>(), 0.094531, 1e-6);
    EXPECT_NEAR(rows[i]["success"]["hi"].get<double>(), 0.905469, 1e-6);
    EXPECT_EQ(rows[i]["time_to_goal_s"]["median"], 0.0);
    EXPECT_EQ(rows[i]["time_to_goal_s"]["n"], 1);
  }
  EXPECT_EQ(rows[2]["runs"], 4);
  EXPECT_EQ(rows[2]["held"], 2);
  const int failed = rows[2]["failures"]["wall"].get<int>() + rows[2]["failures"]["split"].get<int>() +
                     rows[2]["failures"]["timeout"].get<int>();
  EXPECT_EQ(failed, 2);

  // The map: one panel per noise level, the goals held and failed, which renders.
  const plot::Figure map = pose_success_map({set});
  ASSERT_EQ(map.panels.size(), 2u);
  EXPECT_NE(map.panels[0].title.find("noise 0 N: 1 of 2 held"), std::string::npos) << map.panels[0].title;
  EXPECT_NE(map.panels[1].title.find("noise 20 N: 1 of 2 held"), std::string::npos) << map.panels[1].title;
  std::size_t held_points = 0, failed_points = 0;
  for (const plot::ScatterSeries& s : map.panels[0].scatters)
    (s.label.rfind("held", 0) == 0 ? held_points : failed_points) += s.x.size();
  EXPECT_EQ(held_points, 1u);
  EXPECT_EQ(failed_points, 1u);
  // The walls, the start's outline and one angle segment per goal.
  EXPECT_EQ(map.panels[0].lines.size(), 4u);
  EXPECT_NO_THROW(plot::validate(map));
  const render::Image img = plot::render_image(map, 1.0);
  EXPECT_GT(img.width, 100);

  // The folders: as given, as a list, or the folder that holds them.
  const std::string parent = fs::path(small_sweep()).parent_path().string();
  EXPECT_EQ(pose_benchmark_dirs(small_sweep()), std::vector<std::string>{small_sweep()});
  EXPECT_EQ(pose_benchmark_dirs(parent), std::vector<std::string>{small_sweep()});
  EXPECT_EQ(pose_benchmark_dirs(small_sweep() + "," + parent),
            (std::vector<std::string>{small_sweep(), small_sweep()}));
}

/// The header of a hand-written runs.csv of Alg. 1 with two start poses.
const char* kHeader =
    "run,controller.pose-naive.x_m,controller.pose-naive.y_m,controller.pose-naive.theta_rad,object.x_m,object.y_m,"
    "object.theta_rad,seed,status,error,outcome.held,outcome.time_to_goal_s,outcome.final_dx_m,outcome.final_dy_m,"
    "outcome.final_angle_error_deg,outcome.failure_wall,outcome.failure_split,outcome.failure_timeout,simulated_s\n";

/// A sweep folder of Alg. 1 (base scenario pose-naive, 600 s as the benchmark) with the given runs.csv text.
std::string hand_written(const std::string& name, const std::string& runs_csv) {
  const std::string d = temp_dir(name);
  write_file_atomic(d + "/base_scenario.toml",
                    to_toml(load_scenario("pose-naive", {"run.duration_s=600"}), TomlKeys::all));
  write_file_atomic(d + "/runs.csv", runs_csv);
  return d;
}

TEST(PoseBenchmark, TableFromAHandWrittenSweep) {
  const std::string a = ",10,22,1.5707963267948966,", b = ",21.4,27.7,2.9,";
  const std::string d =
      hand_written("gs_pose_benchmark_hand",
                   std::string(kHeader) + "0,30,20,0.5" + a + "1,ok,,1,100,0.2,-0.5,1,0,0,0,130\n" + "1,31,20,0.5" + a +
                       "2,ok,,1,300,-0.1,0.3,2,0,0,0,330\n" + "2,32,20,0.5" + a + "3,ok,,1,200,0.4,0.1,3,0,0,0,230\n" +
                       "3,33,20,0.5" + a + "4,ok,,0,,5,-7,40,1,0,0,600\n" + "4,34,20,0.5" + a +
                       "5,error,\"controller.pose-naive.x_m: out of range\",,,,,,,,,\n" + "5,30,20,0.5" + b +
                       "6,ok,,0,,1,2,10,0,0,1,600\n" + "6,31,20,0.5" + b + "7,ok,,0,,-3,0.5,20,0,1,0,600\n" +
                       "7,32,20,0.5" + b + "8,ok,,1,50,0.1,0.1,0.5,0,0,0,80\n");
  const PoseBenchmarkSet set = read_pose_benchmark_sweep(d);
  EXPECT_EQ(set.controller, "Alg. 1 (pose-naive)");
  EXPECT_EQ(set.type, "pose-naive");
  EXPECT_EQ(set.variant, "");
  ASSERT_EQ(set.runs.size(), 8u);
  EXPECT_FALSE(set.runs[4].ok);
  EXPECT_EQ(set.runs[3].failure, "wall");
  EXPECT_EQ(set.runs[6].failure, "split");
  EXPECT_EQ(set.runs[1].goal.x_m, 31.0);
  EXPECT_EQ(set.runs[5].start.y_m, 27.7);
  EXPECT_EQ(set.runs[0].noise_N, 0.0);  // the base scenario's

  // Two starts, one noise level: a row per start, then one over both.
  const nlohmann::json rows = pose_benchmark_table({set}, 0.95);
  ASSERT_EQ(rows.size(), 3u);
  const nlohmann::json& ra = rows[0];
  EXPECT_EQ(ra["start"], "the preset's (10.0 m, 22.0 m, 90°)");
  EXPECT_EQ(ra["runs"], 5);
  EXPECT_EQ(ra["held"], 3);
  EXPECT_EQ(ra["errors"], 1);
  // Wilson's interval of 3 of 5 at 95 %.
  EXPECT_NEAR(ra["success"]["value"].get<double>(), 0.6, 1e-12);
  EXPECT_NEAR(ra["success"]["lo"].get<double>(), 0.230724, 1e-6);
  EXPECT_NEAR(ra["success"]["hi"].get<double>(), 0.882379, 1e-6);
  // Times 100, 200, 300 s: median 200, 90th percentile (nearest rank: the 3rd of 3) 300.
  EXPECT_EQ(ra["time_to_goal_s"]["median"], 200.0);
  EXPECT_EQ(ra["time_to_goal_s"]["p90"], 300.0);
  // Larger per-axis errors 0.5, 0.3, 0.4, 7: median 0.45, p90 (the 4th of 4) 7, max 7.
  EXPECT_NEAR(ra["final_axis_error_m"]["median"].get<double>(), 0.45, 1e-12);
  EXPECT_EQ(ra["final_axis_error_m"]["p90"], 7.0);
  EXPECT_EQ(ra["final_axis_error_m"]["max"], 7.0);
  EXPECT_EQ(ra["final_angle_error_deg"]["median"], 2.5);
  EXPECT_EQ(ra["failures"], (nlohmann::json{{"wall", 1}, {"split", 0}, {"timeout", 0}}));
  EXPECT_EQ(ra["simulated_s"], 130.0 + 330 + 230 + 600);
  const nlohmann::json& rb = rows[1];
  EXPECT_EQ(rb["start"], "drawn (21.4 m, 27.7 m, 166°)");
  EXPECT_EQ(rb["runs"], 3);
  EXPECT_EQ(rb["held"], 1);
  EXPECT_NEAR(rb["success"]["lo"].get<double>(), 0.061492, 1e-6);
  EXPECT_EQ(rb["failures"], (nlohmann::json{{"wall", 0}, {"split", 1}, {"timeout", 1}}));
  const nlohmann::json& all = rows[2];
  EXPECT_EQ(all["start"], "every start");
  EXPECT_EQ(all["runs"], 8);
  EXPECT_EQ(all["held"], 4);
  EXPECT_NEAR(all["success"]["lo"].get<double>(), 0.215216, 1e-6);
  EXPECT_EQ(all["time_to_goal_s"]["median"], 150.0);  // 50, 100, 200, 300
  EXPECT_EQ(all["time_to_goal_s"]["p90"], 300.0);

  // The map has a panel per start; the error run is marked as one.
  const plot::Figure map = pose_success_map({set});
  ASSERT_EQ(map.panels.size(), 2u);
  bool error_marked = false;
  for (const plot::ScatterSeries& s : map.panels[0].scatters)
    if (s.label == "run error") error_marked = s.x.size() == 1 && s.x[0] == 34.0;
  EXPECT_TRUE(error_marked);
  // Held at 100, 200, 300 s of a 600 s limit (bins of 150 s): one in each of the first three.
  std::vector<std::string> labels;
  for (const plot::ScatterSeries& s : map.panels[0].scatters) {
    labels.push_back(s.label);
    EXPECT_EQ(s.x.size(), 1u) << s.label;
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"held, goal at 0–150 s", "held, goal at 150–300 s",
                                              "held, goal at 300–450 s", "failed: wall", "run error"}));

  // The runs as CSV: a header and one line per run.
  const std::string csv = pose_benchmark_runs_csv({set});
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_NE(csv.find("\npose-naive,,10,22,1.5707963267948966,0,33,20,0.5,ok,0,,5,-7,40,wall,600\n"), std::string::npos)
      << csv;
}

TEST(PoseBenchmark, BadFoldersAreErrorsNamingTheFileLineAndColumn) {
  const std::string row = "0,30,20,0.5,10,22,1.5,1,ok,,1,100,0.2,-0.5,1,0,0,0,130\n";
  // A missing column.
  std::string header = kHeader;
  header.replace(header.find("outcome.held"), 12, "outcome.hold");
  const std::string d1 = hand_written("gs_pose_benchmark_bad1", header + row);
  EXPECT_EQ(error_of([&] { read_pose_benchmark_sweep(d1); }), d1 + "/runs.csv:1: missing column 'outcome.held'");
  // A malformed cell, a flag that is not 0 or 1, a failed run without a cause.
  const std::string d2 =
      hand_written("gs_pose_benchmark_bad2",
                   std::string(kHeader) + row + "1,30,20,0.5,10,22,1.5,1,ok,,1,100,abc,-0.5,1,0,0,0,130\n");
  const std::string e2 = error_of([&] { read_pose_benchmark_sweep(d2); });
  EXPECT_NE(e2.find(d2 + "/runs.csv:3"), std::string::npos) << e2;
  EXPECT_NE(e2.find("outcome.final_dx_m"), std::string::npos) << e2;
  const std::string d3 = hand_written("gs_pose_benchmark_bad3",
                                      std::string(kHeader) + "0,30,20,0.5,10,22,1.5,1,ok,,2,100,0,0,1,0,0,0,1\n");
  EXPECT_EQ(error_of([&] { read_pose_benchmark_sweep(d3); }),
            d3 + "/runs.csv:2: column 'outcome.held': 2 is neither 0 nor 1");
  const std::string d4 =
      hand_written("gs_pose_benchmark_bad4", std::string(kHeader) + "0,30,20,0.5,10,22,1.5,1,ok,,0,,0,0,1,0,0,0,1\n");
  EXPECT_NE(error_of([&] { read_pose_benchmark_sweep(d4); }).find(d4 + "/runs.csv:2: a run that did not hold"),
            std::string::npos);
  // No base scenario; a folder without sweeps; a path that does not exist.
  const std::string d5 = temp_dir("gs_pose_benchmark_bad5");
  write_file_atomic(d5 + "/runs.csv", std::string(kHeader) + row);
  EXPECT_EQ(error_of([&] { read_pose_benchmark_sweep(d5); }),
            d5 + "/base_scenario.toml: missing (a sweep folder holds the base scenario it ran)");
  const std::string empty = temp_dir("gs_pose_benchmark_empty");
  EXPECT_NE(error_of([&] { pose_benchmark_dirs(empty); }).find("holds no runs.csv, and no sub-folder of it does"),
            std::string::npos);
  EXPECT_NE(error_of([&] { pose_benchmark_dirs(empty + "/nope"); }).find("/nope is not a folder"), std::string::npos);
  EXPECT_EQ(error_of([&] { pose_benchmark_dirs(","); }), "--pose-benchmark: no folder given");
  // A base scenario of another task.
  const std::string d6 = hand_written("gs_pose_benchmark_bad6", std::string(kHeader) + row);
  write_file_atomic(d6 + "/base_scenario.toml", to_toml(load_scenario("door"), TomlKeys::all));
  EXPECT_NE(error_of([&] { read_pose_benchmark_sweep(d6); }).find("is not a pose controller"), std::string::npos);
}

TEST(PoseBenchmark, TheReportsSubsetIsTheBenchmarksFirstGoalsFromThePresetsStart) {
  const sweep::SweepDef def = sweep::parse_sweep(pose_benchmark_toml(), "pose_benchmark.toml");
  ASSERT_GE(def.parameters.size(), 3u);
  ASSERT_GE(def.parameters[0].values.size(), 12u);
  const std::vector<ClaimRun> runs = pose_subset_runs(12, 0);
  ASSERT_EQ(runs.size(), 12u);
  const Scenario preset = load_scenario("pose");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SCOPED_TRACE(i);
    const Scenario& s = runs[i].scenario;
    EXPECT_EQ(runs[i].name, fmt::format("pose_goal_{:02}", i + 1));
    const auto g = goal_pose(s.controller);
    ASSERT_TRUE(g);
    EXPECT_EQ(g->x_m, def.parameters[0].values[i].x);
    EXPECT_EQ(g->y_m, def.parameters[1].values[i].x);
    EXPECT_EQ(g->theta_rad, def.parameters[2].values[i].x);
    EXPECT_EQ(s.object.x_m, preset.object.x_m);
    EXPECT_EQ(s.object.y_m, preset.object.y_m);
    EXPECT_EQ(s.object.theta_rad, preset.object.theta_rad);
    EXPECT_EQ(s.noise.brownian_force_N, 0.0);
    EXPECT_TRUE(s.run.stop_when_decided);
    EXPECT_EQ(s.run.duration_s, 600.0);  // the benchmark's limit
    // The benchmark's own seed for that run (goal i, first start, first noise level).
    EXPECT_EQ(s.run.seed, sweep::run_spec(def, i * def.runs() / def.parameters[0].values.size()).seed);
  }
  const std::vector<ClaimRun> quick = pose_subset_runs(4, 60);
  ASSERT_EQ(quick.size(), 4u);
  EXPECT_EQ(quick[3].scenario.run.duration_s, 60.0);
  EXPECT_EQ(quick[3].name, "pose_goal_04");
}

TEST(PoseBenchmark, TheSubsetIsReadBackFromItsRunFolders) {
  const std::vector<ClaimRun> runs = pose_subset_runs(2, 60);
  const std::string d = temp_dir("gs_pose_benchmark_subset");
  fs::create_directories(d + "/pose_goal_01");
  fs::create_directories(d + "/pose_goal_02");
  write_file_atomic(d + "/pose_goal_01/summary.json",
                    R"({"simulated_s": 50, "outcome": {"held": true, "time_to_goal_s": 20, "final_dx_m": 0.5,
                        "final_dy_m": -0.25, "final_angle_error_deg": 3, "failure": null}})");
  write_file_atomic(d + "/pose_goal_02/summary.json",
                    R"({"simulated_s": 60, "outcome": {"held": false, "time_to_goal_s": null, "final_dx_m": 9,
                        "final_dy_m": 2, "final_angle_error_deg": 30, "failure": "timeout"}})");
  const PoseBenchmarkSet set = read_pose_subset(d, runs);
  ASSERT_EQ(set.runs.size(), 2u);
  EXPECT_TRUE(set.runs[0].held);
  EXPECT_EQ(set.runs[0].time_to_goal_s, 20.0);
  EXPECT_EQ(set.runs[1].failure, "timeout");
  EXPECT_EQ(set.runs[1].goal.x_m, goal_pose(runs[1].scenario.controller)->x_m);
  EXPECT_EQ(set.duration_s, 60.0);
  const nlohmann::json rows = pose_benchmark_table({set}, 0.95);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["held"], 1);
  EXPECT_EQ(rows[0]["final_axis_error_m"]["max"], 9.0);
  // A failure cause that is not one of the three is an error naming the file.
  write_file_atomic(d + "/pose_goal_02/summary.json",
                    R"({"simulated_s": 60, "outcome": {"held": false, "final_dx_m": 9, "final_dy_m": 2,
                        "final_angle_error_deg": 30, "failure": "bored"}})");
  EXPECT_NE(error_of([&] { read_pose_subset(d, runs); }).find("pose_goal_02/summary.json: \"failure\" must be"),
            std::string::npos);
}

}  // namespace
}  // namespace gs::reports
