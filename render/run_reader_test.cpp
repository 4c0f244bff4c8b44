// SPDX-License-Identifier: MIT
// A saved run folder is read back exactly, and a missing or corrupt one fails with a message that
// names the file, the line and the column.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run.h"
#include "core/scenario.h"
#include "render/view.h"
#include "render/run_reader.h"
#include "render/sheet.h"

namespace gs::render {
namespace {

namespace fs = std::filesystem;

class RunReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("gs_run_reader_" + std::to_string(getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    Scenario s = load_scenario("door");
    s.run.duration_s = 0.5;  // 30 steps
    s.run.robots_every = 10;
    RunOptions o;
    o.out_dir = dir_;
    o.quiet = true;
    o.keep_rows = true;
    result_ = run_scenario(s, o);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Replaces line `line` (1-based) of a file in the run folder.
  void edit_line(const std::string& file, int line, const std::string& text) {
    std::ifstream in(dir_ + "/" + file);
    std::stringstream out;
    std::string l;
    for (int i = 1; std::getline(in, l); ++i) out << (i == line ? text : l) << "\n";
    in.close();
    write_file_atomic(dir_ + "/" + file, out.str());
  }
  std::string line_of(const std::string& file, int line) {
    std::ifstream in(dir_ + "/" + file);
    std::string l;
    for (int i = 1; std::getline(in, l); ++i)
      if (i == line) return l;
    return {};
  }
  std::string error_of() {
    try {
      load_run(dir_);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  }

  std::string dir_;
  RunResult result_;
};

TEST_F(RunReaderTest, ReadsTheRunBackExactly) {
  const RunData run = load_run(dir_);
  ASSERT_EQ(run.rows.size(), 31u);      // steps 0..30
  ASSERT_EQ(run.snapshots.size(), 4u);  // steps 0, 10, 20, 30
  EXPECT_EQ(run.geometry.robot_count, 144);
  EXPECT_EQ(run.geometry.object_kind, ObjectKind::door);
  EXPECT_DOUBLE_EQ(run.geometry.object_length_m, 12.0);
  EXPECT_DOUBLE_EQ(run.geometry.pivot_radius_m, 0.5);
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    const TrajectoryRow& r = result_.rows[i];
    EXPECT_EQ(run.rows[i].step, r.step);
    // Shortest round-trip doubles: bit-identical.
    EXPECT_EQ(run.rows[i].object_theta_rad, r.object.theta_rad);
    EXPECT_EQ(run.rows[i].mean_x_m, r.swarm.mean_m.x);
    EXPECT_EQ(run.rows[i].u_y_N, r.u_N.y);
  }
  for (const RobotSnapshot& s : run.snapshots) {
    EXPECT_EQ(run.rows[s.row].step, s.step);
    EXPECT_EQ(s.robots.size(), 144u);
  }
  long contacts = 0;
  for (const RobotSample& r : run.snapshots.back().robots) contacts += r.contact ? 1 : 0;
  EXPECT_EQ(contacts, run.rows[run.snapshots.back().row].n_contact);
}

TEST_F(RunReaderTest, MissingFolderNamesIt) {
  const std::string missing = dir_ + "/nope";
  try {
    load_run(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST_F(RunReaderTest, MissingFileNamesIt) {
  fs::remove(dir_ + "/robots.csv");
  EXPECT_NE(error_of().find("robots.csv: missing"), std::string::npos) << error_of();
}

TEST_F(RunReaderTest, MissingColumnNamesIt) {
  std::string header = line_of("trajectory.csv", 1);
  header.replace(header.find("u_y_N"), 5, "u_z_N");
  edit_line("trajectory.csv", 1, header);
  const std::string e = error_of();
  EXPECT_NE(e.find("trajectory.csv:1"), std::string::npos) << e;
  EXPECT_NE(e.find("u_y_N"), std::string::npos) << e;
}

TEST_F(RunReaderTest, CorruptCellNamesFileLineAndColumn) {
  std::string l = line_of("robots.csv", 3);  // step 0, robot 1
  l.replace(l.find(",0,1,") + 5, 1, "abc");  // x_m starts right after "step,t_s,id,"
  edit_line("robots.csv", 3, l);
  const std::string e = error_of();
  EXPECT_NE(e.find("robots.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("x_m"), std::string::npos) << e;
}

TEST_F(RunReaderTest, BadContactFlagIsAnError) {
  std::string l = line_of("robots.csv", 2);
  l.back() = '7';
  edit_line("robots.csv", 2, l);
  const std::string e = error_of();
  EXPECT_NE(e.find("robots.csv:2"), std::string::npos) << e;
  EXPECT_NE(e.find("rho"), std::string::npos) << e;
}

TEST_F(RunReaderTest, TruncatedSnapshotIsAnError) {
  // Drop the last robot of the last snapshot: 143 robots where the scenario has 144.
  std::ifstream in(dir_ + "/robots.csv");
  std::stringstream all;
  all << in.rdbuf();
  std::string text = all.str();
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  write_file_atomic(dir_ + "/robots.csv", text);
  const std::string e = error_of();
  EXPECT_NE(e.find("robots.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("143 robots"), std::string::npos) << e;
}

TEST_F(RunReaderTest, SnapshotWithoutTrajectoryRowIsAnError) {
  // Remove the trajectory row of step 10 (line 12: header + steps 0..9 before it).
  std::ifstream in(dir_ + "/trajectory.csv");
  std::stringstream out;
  std::string l;
  for (int i = 1; std::getline(in, l); ++i)
    if (i != 12) out << l << "\n";
  in.close();
  write_file_atomic(dir_ + "/trajectory.csv", out.str());
  const std::string e = error_of();
  EXPECT_NE(e.find("robots.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("step 10 has no row"), std::string::npos) << e;
}

TEST_F(RunReaderTest, CorruptScenarioIsAnError) {
  write_file_atomic(dir_ + "/scenario.toml", "[workspace]\nwidth_m = \"wide\"\n");
  const std::string e = error_of();
  EXPECT_NE(e.find("scenario.toml"), std::string::npos) << e;
}

TEST_F(RunReaderTest, TrailsAreKeptEveryTenSteps) {
  const RunData run = load_run(dir_);
  ReplayCursor cursor(run);
  EXPECT_EQ(cursor.scene(3).mean_trail_m.size(), 4u);  // steps 0, 10, 20, 30
  EXPECT_EQ(cursor.scene(1).mean_trail_m.size(), 2u);  // going back rebuilds
  const Scene s = cursor.scene(2);
  ASSERT_EQ(s.object_trail_m.size(), 3u);
  EXPECT_EQ(s.object_trail_m[2].x, run.rows[20].object_x_m);
  EXPECT_EQ(s.robots.size(), 144u);
  EXPECT_EQ(snapshot_at_time(run, 0.2), 1u);  // snapshots at 0, 1/6, 1/3, 1/2 s
  EXPECT_EQ(snapshot_at_time(run, 99.0), 3u);
}

TEST(RenderOptionsTest, SizesAndTimesAreChecked) {
  int w = 0, h = 0;
  parse_image_size("640x360", w, h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 360);
  EXPECT_THROW(parse_image_size("640", w, h), Error);
  EXPECT_THROW(parse_image_size("640x", w, h), Error);
  EXPECT_THROW(parse_image_size("8x8", w, h), Error);
  EXPECT_THROW(parse_image_size("axb", w, h), Error);
  const std::vector<double> t = parse_times("0, 1.5,12");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[1], 1.5);
  EXPECT_THROW(parse_times("1,,2"), Error);
  EXPECT_THROW(parse_times("-1"), Error);
  EXPECT_THROW(parse_times("1,x"), Error);
}

}  // namespace
}  // namespace gs::render
