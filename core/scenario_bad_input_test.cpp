// SPDX-License-Identifier: MIT
// The bad-input catalogue for scenario TOML (issue 9): every malformed input below must be
// refused with gs::Error whose message holds the file name, the line, the field and the reason.
// A second table holds the bounds that keep Box2D in its working range.
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/input_limits.h"
#include "core/scenario.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

struct Case {
  const char* name;
  std::string text;                    // the file's content
  std::vector<std::string> expected;   // substrings of the message ("@" stands for the file's path)
};

std::string tmp_dir() {
  static const std::string d = [] {
    auto p = fs::temp_directory_path() / ("gs_scenario_bad_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p.string();
  }();
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = tmp_dir() + "/" + name + ".toml";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Loads the file and checks the message; the run must also be quick (no hang on bad input).
void expect_refused(const std::string& path, const std::vector<std::string>& expected, const char* name) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    load_scenario_file(path);
    ADD_FAILURE() << name << ": accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (std::string f : expected) {
      if (f.rfind("@", 0) == 0) f = path + f.substr(1);
      EXPECT_NE(what.find(f), std::string::npos) << name << ": '" << f << "' not in: " << what;
    }
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << name;
}

std::string garbage(std::size_t n, bool with_nul, unsigned seed) {
  std::mt19937 g(seed);
  std::string s(n, ' ');
  for (auto& c : s) {
    c = char(g() & 0xff);
    if (!with_nul && c == 0) c = char(0xfe);
  }
  if (with_nul) s[n / 2] = '\0';
  return s;
}

TEST(ScenarioBadInput, Catalogue) {
  const std::vector<Case> cases = {
      // truncated files
      {"truncated_in_string", "[scenario]\nname = \"do", {"@:2:", "string"}},
      {"truncated_after_equals", "[robots]\ncount = 12\nradius_m =", {"@:3:"}},
      {"truncated_in_header", "[robots]\ncount = 12\n[contr", {"@:3:"}},
      {"truncated_in_array", "[controller]\ntargets_rad = [1.0, 2.", {"@:2:"}},
      // wrong types
      {"count_is_string", "[robots]\n\ncount = \"many\"\n", {"@:3:", "robots.count", "expected an integer, found a string"}},
      {"count_is_float", "[robots]\ncount = 12.5\n", {"@:2:", "robots.count", "expected an integer, found a number"}},
      {"radius_is_bool", "[robots]\nradius_m = true\n", {"@:2:", "robots.radius_m", "expected a number, found a boolean"}},
      {"layout_is_number", "[robots]\nlayout = 3\n", {"@:2:", "robots.layout", "expected one of \"grid\", \"random\""}},
      {"continuous_is_string", "[physics]\ncontinuous = \"yes\"\n", {"@:2:", "physics.continuous", "expected true or false"}},
      {"targets_not_numbers", "[controller]\ntargets_rad = [\"a\"]\n", {"@:2:", "controller.targets_rad", "expected an array of numbers"}},
      {"section_is_value", "robots = 3\n", {"@:1:", "robots", "expected a table"}},
      {"unknown_key", "[robots]\ncount = 12\ncolour = \"red\"\n", {"@:3:", "robots.colour", "unknown key"}},
      {"date_for_number", "[run]\nduration_s = 1979-05-27\n", {"@:2:", "run.duration_s", "expected a number, found a date"}},
      // NaN and infinity
      {"radius_nan", "[robots]\nradius_m = nan\n", {"@:2:", "robots.radius_m", "must be finite"}},
      {"dt_inf", "[physics]\ndt_s = inf\n", {"@:2:", "physics.dt_s", "must be finite"}},
      {"length_minus_inf", "[object]\nlength_m = -inf\n", {"@:2:", "object.length_m", "must be finite"}},
      {"target_nan", "[controller]\ntargets_rad = [1.0, nan]\n", {"@:2:", "controller.targets_rad", "must be finite"}},
      {"gain_nan", "[controller]\nkp_N_per_m = -nan\n", {"@:2:", "controller.kp_N_per_m", "must be finite"}},
      // negative sizes
      {"radius_negative", "[robots]\nradius_m = -0.2\n", {"@:2:", "robots.radius_m", "out of range [0.01, 10]", "Box2D"}},
      {"workspace_negative", "[workspace]\nwidth_m = -37.0\n", {"@:2:", "workspace.width_m", "out of range"}},
      {"object_length_negative", "[object]\nlength_m = -3.0\n", {"@:2:", "object.length_m", "out of range", "Box2D"}},
      {"pitch_negative", "[robots]\ngrid_pitch_m = -0.4\n", {"@:2:", "robots.grid_pitch_m", "out of range"}},
      {"duration_negative", "[run]\nduration_s = -1.0\n", {"@:2:", "run.duration_s", "out of range"}},
      {"columns_zero", "[robots]\ngrid_columns = 0\n", {"@:2:", "robots.grid_columns", "out of range"}},
      // robot counts
      {"count_zero", "[robots]\ncount = 0\n", {"@:2:", "robots.count", "out of range [1, 200000]", "at least one robot"}},
      {"count_1e7", "[robots]\ncount = 10000000\n",
       {"@:2:", "robots.count", "10000000 is out of range [1, 200000]", "at most 200000", "before anything is allocated"}},
      {"count_negative", "[robots]\ncount = -5\n", {"@:2:", "robots.count", "out of range"}},
      {"count_beyond_int", "[robots]\ncount = 99999999999999\n", {"@:2:", "robots.count", "out of range"}},
      {"seed_negative", "[run]\nseed = -1\n", {"@:2:", "run.seed", "must not be negative"}},
      // times going backwards: a step of zero or negative length
      {"dt_zero", "[physics]\ndt_s = 0.0\n", {"@:2:", "physics.dt_s", "out of range", "must be > 0"}},
      {"dt_negative", "[physics]\ndt_s = -0.016\n", {"@:2:", "physics.dt_s", "out of range", "must be > 0"}},
      // duplicates within one table (the TOML analogue of duplicate ids in one frame)
      {"duplicate_key", "[robots]\ncount = 12\ncount = 14\n", {"@:3:", "count"}},
      {"duplicate_section", "[robots]\ncount = 12\n[robots]\nradius_m = 0.1\n", {"@:3:", "robots"}},
      // binary garbage and an empty file
      {"garbage_with_nul", garbage(4096, true, 1), {"@:", "binary data (NUL byte)"}},
      {"garbage_no_nul", garbage(4096, false, 2), {"@:1:"}},
      {"nul_after_valid_line", std::string("[robots]\ncount = 12\n\0\n", 23), {"@:3:", "NUL byte"}},
      {"empty", "", {"@:", "empty"}},
      {"only_whitespace", "  \n\n\t\n", {"@:", "empty"}},
  };
  for (const auto& c : cases) expect_refused(write(c.name, c.text), c.expected, c.name);
}

// A line (and file) far beyond the limit: refused from its size, without reading it all.
TEST(ScenarioBadInput, HugeLineIsRefusedBeforeReading) {
  {
    const std::string path = write("long_line", "[scenario]\ndescription = \"" + std::string(kMaxTomlBytes + 10, 'x'));
    expect_refused(path, {path, "larger than the 4194304 byte limit"}, "long_line");
  }
  // A sparse 1 GB file: the reader must stop after the limit (and so finish quickly).
  const std::string path = tmp_dir() + "/sparse_1gb.toml";
  {
    const std::string head = "[scenario]\ndescription = \"";
    int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::write(fd, head.data(), head.size()), ssize_t(head.size()));
    ASSERT_EQ(::ftruncate(fd, off_t(1) << 30), 0);
    ::close(fd);
  }
  expect_refused(path, {path, "larger than the 4194304 byte limit", "refused before reading"}, "sparse_1gb");
  fs::remove(path);
}

// Values that would make Box2D misbehave, each refused with the reason (Box2D units: 1 m = 1 unit).
TEST(ScenarioBounds, BoxTwoDRanges) {
  const std::vector<Case> cases = {
      {"radius_small", "[robots]\nradius_m = 0.009\n", {"@:2:", "robots.radius_m", "out of range [0.01, 10]", "1 m = 1 unit", "tunnel"}},
      {"radius_large", "[robots]\ncount = 1\nradius_m = 10.5\n", {"@:3:", "robots.radius_m", "out of range [0.01, 10]", "sluggish"}},
      {"dt_large", "[physics]\ndt_s = 0.11\n", {"@:2:", "physics.dt_s", "out of range [1e-05, 0.1]", "above 0.1 s"}},
      {"velocity_iterations_zero", "[physics]\nvelocity_iterations = 0\n", {"@:2:", "physics.velocity_iterations", "out of range [1, 1000]", "at least 1"}},
      {"position_iterations_huge", "[physics]\nposition_iterations = 5000\n", {"@:2:", "physics.position_iterations", "out of range [1, 1000]"}},
      {"object_thin", "[object]\nwidth_m = 0.005\n", {"@:2:", "object.width_m", "out of range [0.01, 50]", "polygon skin"}},
      {"object_long", "[object]\nlength_m = 60.0\n", {"@:2:", "object.length_m", "out of range [0.01, 50]"}},
      {"robot_density_zero", "[robots]\ndensity_kg_m2 = 0.0\n", {"@:2:", "robots.density_kg_m2", "out of range", "massless"}},
      {"object_density_negative", "[object]\ndensity_kg_m2 = -1.0\n", {"@:2:", "object.density_kg_m2", "out of range", "massless"}},
      {"grid_overlap", "[robots]\ngrid_pitch_m = 0.37\n", {"@", "robots.grid_pitch_m", "0.37 m is less than a robot diameter (0.4 m)", "0.02 m, 5 % of a diameter"}},
      {"grid_pitch_zero", "[robots]\ngrid_pitch_m = 0.0\n", {"@", "robots.grid_pitch_m", "0 m is less than a robot diameter"}},
      {"too_many_for_workspace", "[robots]\ncount = 20000\nradius_m = 0.2\n", {"@", "robots.count", "cannot fit", "densest packing holds at most 5490"}},
      {"random_too_dense",
       "[robots]\nlayout = \"random\"\ncount = 200\nbox_x0_m = 1.0\nbox_y0_m = 1.0\nbox_x1_m = 4.0\nbox_y1_m = 4.0\n",
       {"@", "robots.count", "do not fit in the 3 x 3 m random box", "at most 33 robots"}},
      {"random_too_many", "[workspace]\nwidth_m = 1000.0\nheight_m = 1000.0\n[robots]\nlayout = \"random\"\ncount = 30000\n"
       "box_x1_m = 900.0\nbox_y1_m = 900.0\n",
       {"@", "robots.count", "30000 robots in a random layout: at most 20000", "O(n^2)"}},
      {"random_box_outside", "[robots]\nlayout = \"random\"\ncount = 10\nbox_x1_m = 50.0\n", {"@", "robots.box_x0_m", "not inside the free region"}},
      {"random_box_tiny", "[robots]\nlayout = \"random\"\ncount = 1\nbox_x1_m = 1.1\n", {"@", "robots.box_x1_m", "smaller than one robot"}},
      {"radius_float_precision", "[workspace]\nwidth_m = 9000.0\nheight_m = 9000.0\n[robots]\nradius_m = 0.5\n",
       {"@", "robots.radius_m", "32-bit floats", "at least 1e-4 of the workspace's largest side (0.9 m)"}},
      {"object_outside", "[object]\nkind = \"rectangle\"\nx_m = -5.0\n", {"@", "object.x_m", "outside the free region"}},
      {"pivot_outside", "[object]\npivot_y_m = 30.0\n", {"@", "object.pivot_x_m", "outside the workspace"}},
      {"too_many_steps", "[physics]\ndt_s = 1e-05\n[run]\nduration_s = 1e6\n", {"@", "run.duration_s", "more than 1e9 steps"}},
  };
  for (const auto& c : cases) expect_refused(write(c.name, c.text), c.expected, c.name);
}

// The limits must not refuse what the project ships.
TEST(ScenarioBounds, BuiltinsStillValidate) {
  ASSERT_FALSE(builtin_scenarios().empty());
  for (const auto& b : builtin_scenarios()) EXPECT_NO_THROW(load_scenario(b.name)) << b.name;
  // The limit itself is allowed (a grid of 200,000 small robots in a large workspace).
  EXPECT_NO_THROW(load_scenario_text("[workspace]\nwidth_m = 600.0\nheight_m = 600.0\n[robots]\ncount = 200000\n"
                                     "radius_m = 0.5\ngrid_x0_m = 1.0\ngrid_y0_m = 1.0\ngrid_columns = 400\ngrid_pitch_m = 1.0\n",
                                     "limit.toml"));
  // A pitch a hair under the diameter (within what the solver resolves) is still accepted.
  EXPECT_NO_THROW(load_scenario_text("[robots]\ngrid_pitch_m = 0.38\n", "slop.toml"));
}

}  // namespace
}  // namespace gs
