// SPDX-License-Identifier: MIT
// Reading trajectory.csv back into a RunTable: a force-mode run and a lights-mode run written by
// run_scenario() read back equal to the in-memory rows (light_mask included), and a file without
// the light_mask column (as written before it existed) still reads, with NaN there.
#include "reports/run_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run.h"
#include "reports/figure_run.h"

namespace gs::reports {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& tag) {
  const std::string d = (fs::temp_directory_path() / ("gs_run_table_" + tag + "_" + std::to_string(getpid()))).string();
  fs::remove_all(d);
  return d;
}

RunResult run_to(const std::string& scenario, double duration_s, const std::string& dir) {
  Scenario s = load_scenario(scenario);
  s.run.duration_s = duration_s;
  RunOptions ro;
  ro.quiet = true;
  ro.keep_rows = true;
  ro.out_dir = dir;
  return run_scenario(s, ro);
}

// Same value, NaN equal to NaN.
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(RunTable, TrajectoryHeaderEndsWithLightMask) {
  const std::string header = kTrajectoryColumns;
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "light_mask");
  const auto& cols = run_table_columns();
  std::string raw;
  for (const auto& c : cols) {
    if (c == "object_theta_deg") break;
    raw += (raw.empty() ? "" : ",") + c;
  }
  EXPECT_EQ(raw, header);
}

TEST(RunTable, ForceModeRunReadsBackAsInMemory) {
  const std::string dir = temp_dir("door");
  const RunResult r = run_to("door", 0.5, dir);
  const RunTable disk = read_run_table(dir + "/trajectory.csv");
  const RunTable mem = table_from_rows(r.rows);
  ASSERT_EQ(disk.names, run_table_columns());
  ASSERT_EQ(disk.rows(), r.rows.size());
  for (const auto& name : disk.names)
    for (std::size_t i = 0; i < disk.rows(); ++i)
      ASSERT_TRUE(same(disk.column(name)[i], mem.column(name)[i])) << name << " row " << i;
  for (double m : disk.column("light_mask")) EXPECT_TRUE(std::isnan(m));  // force mode: empty cells
  fs::remove_all(dir);
}

TEST(RunTable, LightsModeRunReadsBackItsMasks) {
  const std::string dir = temp_dir("kilobot");
  const RunResult r = run_to("kilobot", 1.0, dir);
  const RunTable t = read_run_table(dir + "/trajectory.csv");
  ASSERT_EQ(t.rows(), r.rows.size());
  const auto& mask = t.column("light_mask");
  int lit = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    ASSERT_GE(r.rows[i].light_mask, 0);
    EXPECT_EQ(mask[i], r.rows[i].light_mask) << "row " << i;
    lit += mask[i] > 0;
  }
  EXPECT_GT(lit, 0);  // some light was on
  EXPECT_EQ(t.column("t_s").back(), r.rows.back().t_s);
  fs::remove_all(dir);
}

TEST(RunTable, FileWithoutLightMaskColumnReads) {
  const std::string dir = temp_dir("old");
  const RunResult r = run_to("door", 0.25, dir);
  // Drop the last column, as in files written before it existed.
  std::istringstream in(read_file(dir + "/trajectory.csv"));
  std::string line, cut;
  while (std::getline(in, line)) cut += line.substr(0, line.rfind(',')) + "\n";
  write_file_atomic(dir + "/trajectory.csv", cut);
  const RunTable t = read_run_table(dir + "/trajectory.csv");
  EXPECT_EQ(t.names, run_table_columns());
  ASSERT_EQ(t.rows(), r.rows.size());
  for (double m : t.column("light_mask")) EXPECT_TRUE(std::isnan(m));
  EXPECT_EQ(t.column("object_theta_rad")[2], r.rows[2].object.theta_rad);
  fs::remove_all(dir);
}

TEST(RunTable, BadFilesNameFileAndLine) {
  const std::string dir = temp_dir("bad");
  make_dirs(dir);
  run_to("door", 0.1, dir);
  std::string text = read_file(dir + "/trajectory.csv");
  const std::size_t second = text.find('\n', text.find('\n') + 1) + 1;   // start of line 3
  const std::size_t comma = text.find(',', text.find(',', second) + 1);  // after step, t_s
  const std::size_t end = text.find(',', comma + 1);
  std::string broken = text.substr(0, comma + 1) + "flying" + text.substr(end);
  write_file_atomic(dir + "/trajectory.csv", broken);
  try {
    read_run_table(dir + "/trajectory.csv");
    FAIL() << "an unknown mode was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("flying"), std::string::npos) << e.what();
  }
  // A missing required column.
  write_file_atomic(dir + "/trajectory.csv", "step,t_s\n0,0\n");
  EXPECT_THROW(read_run_table(dir + "/trajectory.csv"), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gs::reports
