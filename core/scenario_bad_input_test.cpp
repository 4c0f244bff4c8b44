// SPDX-License-Identifier: MIT
// The bad-input catalogue for scenario TOML: every malformed input below must be
// refused with gs::Error whose message holds the file name, the line, the field and the reason.
// A second table holds the bounds that keep Box2D in its working range.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/input_limits.h"
#include "core/scenario.h"
#include "core/testing/bad_input.h"

namespace gs {
namespace {

using test::garbage;

const std::string& dir() {
  static const std::string d = test::temp_dir("scenario_bad");
  return d;
}

void load(const std::string& path) { load_scenario_file(path); }

void expect_all_refused(const std::vector<test::BadInput>& cases) {
  test::expect_all_refused(cases, dir(), ".toml", load);
}

TEST(ScenarioBadInput, Catalogue) {
  const std::vector<test::BadInput> cases = {
      // truncated files
      {"truncated_in_string", "[scenario]\nname = \"do", {"@:2: field 'scenario.name': ", "string"}},
      {"truncated_after_equals", "[robots]\ncount = 12\nradius_m =", {"@:3: field 'robots.radius_m': "}},
      {"truncated_in_header", "[robots]\ncount = 12\n[contr", {"@:3: field 'contr': "}},
      {"truncated_in_array",
       "[controller.orientation]\ntargets_rad = [1.0, 2.",
       {"@:2: field 'controller.orientation.targets_rad': "}},
      {"truncated_before_equals", "[robots]\ncount = 12\nradius_m", {"@:3: field 'robots.radius_m': "}},
      // syntax errors name the key on the line, the key whose multi-line value the line
      // continues, or the table the line belongs to
      {"bad_number", "[robots]\n\ncount = 12x\n", {"@:3: field 'robots.count': "}},
      {"bad_in_multiline_array",
       "[controller.orientation]\ntargets_rad = [\n  1.0, # first\n  2.0.5,\n]\n",
       {"@:4: field 'controller.orientation.targets_rad': "}},
      {"dotted_key", "robots.count = 12\nrobots.radius_m = 0..2\n", {"@:2: field 'robots.radius_m': "}},
      {"quoted_key", "[physics]\n\"dt_s\" = 1e\n", {"@:2: field 'physics.dt_s': "}},
      {"no_key_on_line", "[robots]\ncount = 12\n= 0.2\n", {"@:3: field 'robots': "}},
      {"stray_word", "[object]\nlength_m = 2.0\nrectangle\n", {"@:3: field 'object.rectangle': "}},
      {"after_multiline_string",
       "[scenario]\ndescription = \"\"\"\n[robots]\ncount = 1\n\"\"\"\nname = 'a' 'b'\n",
       {"@:6: field 'scenario.name': "}},
      // wrong types
      {"count_is_string",
       "[robots]\n\ncount = \"many\"\n",
       {"@:3:", "robots.count", "expected an integer, found a string"}},
      {"count_is_float", "[robots]\ncount = 12.5\n", {"@:2:", "robots.count", "expected an integer, found a number"}},
      {"radius_is_bool",
       "[robots]\nradius_m = true\n",
       {"@:2:", "robots.radius_m", "expected a number, found a boolean"}},
      {"layout_is_number", "[robots]\nlayout = 3\n", {"@:2:", "robots.layout", "expected one of \"grid\", \"random\""}},
      {"continuous_is_string",
       "[physics]\ncontinuous = \"yes\"\n",
       {"@:2:", "physics.continuous", "expected true or false"}},
      {"targets_not_numbers",
       "[controller.orientation]\ntargets_rad = [\"a\"]\n",
       {"@:2:", "controller.orientation.targets_rad", "expected an array of numbers"}},
      {"section_is_value", "robots = 3\n", {"@:1:", "robots", "expected a table"}},
      {"unknown_key", "[robots]\ncount = 12\ncolour = \"red\"\n", {"@:3:", "robots.colour", "unknown key"}},
      {"date_for_number",
       "[run]\nduration_s = 1979-05-27\n",
       {"@:2:", "run.duration_s", "expected a number, found a date"}},
      // NaN and infinity
      {"radius_nan", "[robots]\nradius_m = nan\n", {"@:2:", "robots.radius_m", "must be finite"}},
      {"dt_inf", "[physics]\ndt_s = inf\n", {"@:2:", "physics.dt_s", "must be finite"}},
      {"length_minus_inf", "[object]\nlength_m = -inf\n", {"@:2:", "object.length_m", "must be finite"}},
      {"target_nan",
       "[controller.orientation]\ntargets_rad = [1.0, nan]\n",
       {"@:2:", "controller.orientation.targets_rad", "must be finite"}},
      {"gain_nan", "[controller]\nkp_N_per_m = -nan\n", {"@:2:", "controller.kp_N_per_m", "must be finite"}},
      // negative sizes
      {"radius_negative",
       "[robots]\nradius_m = -0.2\n",
       {"@:2:", "robots.radius_m", "out of range [0.01, 10]", "Box2D"}},
      {"workspace_negative", "[workspace]\nwidth_m = -37.0\n", {"@:2:", "workspace.width_m", "out of range"}},
      {"object_length_negative", "[object]\nlength_m = -3.0\n", {"@:2:", "object.length_m", "out of range", "Box2D"}},
      {"pitch_negative", "[robots]\ngrid_pitch_m = -0.4\n", {"@:2:", "robots.grid_pitch_m", "out of range"}},
      {"duration_negative", "[run]\nduration_s = -1.0\n", {"@:2:", "run.duration_s", "out of range"}},
      {"columns_zero", "[robots]\ngrid_columns = 0\n", {"@:2:", "robots.grid_columns", "out of range"}},
      // robot counts
      {"count_zero",
       "[robots]\ncount = 0\n",
       {"@:2:", "robots.count", "out of range [1, 200000]", "at least one robot"}},
      {"count_1e7",
       "[robots]\ncount = 10000000\n",
       {"@:2:", "robots.count", "10000000 is out of range [1, 200000]", "at most 200000",
        "before anything is allocated"}},
      {"count_negative", "[robots]\ncount = -5\n", {"@:2:", "robots.count", "out of range"}},
      {"count_beyond_int", "[robots]\ncount = 99999999999999\n", {"@:2:", "robots.count", "out of range"}},
      {"seed_negative", "[run]\nseed = -1\n", {"@:2:", "run.seed", "must not be negative"}},
      // times going backwards: a step of zero or negative length
      {"dt_zero", "[physics]\ndt_s = 0.0\n", {"@:2:", "physics.dt_s", "out of range", "must be > 0"}},
      {"dt_negative", "[physics]\ndt_s = -0.016\n", {"@:2:", "physics.dt_s", "out of range", "must be > 0"}},
      // duplicates within one table (the TOML analogue of duplicate ids in one frame)
      {"duplicate_key", "[robots]\ncount = 12\ncount = 14\n", {"@:3: field 'robots.count': ", "count"}},
      {"duplicate_section", "[robots]\ncount = 12\n[robots]\nradius_m = 0.1\n", {"@:3: field 'robots': "}},
      // binary garbage and an empty file
      {"garbage_with_nul", garbage(4096, 1, 2048), {"@:", "binary data (NUL byte)"}},
      {"garbage_no_nul", garbage(4096, 2), {"@:1:"}},
      {"nul_after_valid_line", std::string("[robots]\ncount = 12\n\0\n", 23), {"@:3:", "NUL byte"}},
      {"empty", "", {"@:", "empty"}},
      {"only_whitespace", "  \n\n\t\n", {"@:", "empty"}},
  };
  expect_all_refused(cases);
}

// A line (and file) far beyond the limit: refused from its size, without reading it all.
TEST(ScenarioBadInput, HugeLineIsRefusedBeforeReading) {
  {
    const std::string path =
        test::put(dir() + "/long_line.toml", "[scenario]\ndescription = \"" + std::string(kMaxTomlBytes + 10, 'x'));
    test::expect_refused([&] { load(path); }, path, {path, "larger than the 4194304 byte limit"}, "long_line");
  }
  // A sparse 1 GB file: the reader must stop after the limit (and so finish quickly).
  test::expect_1gb_file_refused(dir() + "/sparse_1gb.toml", "[scenario]\ndescription = \"", load,
                                {"@", "larger than the 4194304 byte limit", "refused before reading"});
}

// Values that would make Box2D misbehave, each refused with the reason (Box2D units: 1 m = 1 unit).
TEST(ScenarioBounds, BoxTwoDRanges) {
  const std::vector<test::BadInput> cases = {
      {"radius_small",
       "[robots]\nradius_m = 0.009\n",
       {"@:2:", "robots.radius_m", "out of range [0.01, 10]", "1 m = 1 unit", "tunnel"}},
      {"radius_large",
       "[robots]\ncount = 1\nradius_m = 10.5\n",
       {"@:3:", "robots.radius_m", "out of range [0.01, 10]", "sluggish"}},
      {"dt_large", "[physics]\ndt_s = 0.11\n", {"@:2:", "physics.dt_s", "out of range [1e-05, 0.1]", "above 0.1 s"}},
      {"velocity_iterations_zero",
       "[physics]\nvelocity_iterations = 0\n",
       {"@:2:", "physics.velocity_iterations", "out of range [1, 1000]", "at least 1"}},
      {"position_iterations_huge",
       "[physics]\nposition_iterations = 5000\n",
       {"@:2:", "physics.position_iterations", "out of range [1, 1000]"}},
      {"object_thin",
       "[object]\nwidth_m = 0.005\n",
       {"@:2:", "object.width_m", "out of range [0.01, 50]", "polygon skin"}},
      {"object_long", "[object]\nlength_m = 60.0\n", {"@:2:", "object.length_m", "out of range [0.01, 50]"}},
      {"robot_density_zero",
       "[robots]\ndensity_kg_m2 = 0.0\n",
       {"@:2:", "robots.density_kg_m2", "out of range", "massless"}},
      {"object_density_negative",
       "[object]\ndensity_kg_m2 = -1.0\n",
       {"@:2:", "object.density_kg_m2", "out of range", "massless"}},
      {"grid_overlap",
       "[robots]\ngrid_pitch_m = 0.37\n",
       {"@", "robots.grid_pitch_m", "0.37 m is less than a robot diameter (0.4 m)", "0.02 m, 5 % of a diameter"}},
      {"grid_pitch_zero",
       "[robots]\ngrid_pitch_m = 0.0\n",
       {"@", "robots.grid_pitch_m", "0 m is less than a robot diameter"}},
      // a grid that runs into the walls: the row, where it reaches, and the free region of the centres
      {"grid_beyond_right_wall",
       "[workspace]\nwidth_m = 10.0\nheight_m = 10.0\n[robots]\ncount = 24\ngrid_x0_m = 1.0\ngrid_y0_m = 1.0\n"
       "grid_columns = 12\ngrid_pitch_m = 0.85\n[object]\nkind = \"none\"\n",
       {"@:9: field 'robots.grid_pitch_m': row 1 of the grid (12 robots, grid_x0_m + 11 x grid_pitch_m) reaches x = "
        "10.35 m, "
        "beyond the free region [0.2, 9.8] m of the robots' centres (workspace.wall_inset_m to width_m - "
        "wall_inset_m)"}},
      {"grid_one_column_too_many",
       "[workspace]\nwidth_m = 10.0\nheight_m = 10.0\n[robots]\ncount = 24\ngrid_x0_m = 1.0\ngrid_y0_m = 1.0\n"
       "grid_columns = 13\ngrid_pitch_m = 0.8\n[object]\nkind = \"none\"\n",
       {"@:9: field 'robots.grid_pitch_m': row 1 of the grid (13 robots, grid_x0_m + 12 x grid_pitch_m) reaches x = "
        "10.6 m"}},
      {"grid_beyond_top_wall",
       "[robots]\ngrid_columns = 6\n",
       {"@:2: field 'robots.grid_columns': row 24 of the grid (the last: 144 robots in rows of grid_columns = 6, "
        "grid_y0_m + 23 x grid_pitch_m) reaches y = 25.2 m, beyond the free region [0.2, 20.8] m of the robots' "
        "centres (workspace.wall_inset_m to height_m - wall_inset_m)"}},
      {"grid_left_of_wall",
       "[robots]\n\ngrid_x0_m = -5.0\n",
       {"@:3: field 'robots.grid_x0_m': row 1 of the grid starts at x = -5 m, outside the free region [0.2, 37.1333] "
        "m"}},
      {"grid_below_wall",
       "[robots]\ngrid_y0_m = 0.1\n",
       {"@:2: field 'robots.grid_y0_m': row 1 of the grid lies at y = 0.1 m, outside the free region [0.2, 20.8] m"}},
      {"grid_workspace_too_small",
       "[workspace]\nwidth_m = 6.0\n",
       {"@:", "field 'robots.grid_x0_m'", "reaches x = 6.4 m"}},
      {"too_many_for_workspace",
       "[robots]\ncount = 20000\nradius_m = 0.2\n",
       {"@", "robots.count", "cannot fit", "densest packing holds at most 5490"}},
      {"random_too_dense",
       "[robots]\nlayout = \"random\"\ncount = 200\nbox_x0_m = 1.0\nbox_y0_m = 1.0\nbox_x1_m = 4.0\nbox_y1_m = 4.0\n",
       {"@", "robots.count", "do not fit in the 3 x 3 m random box", "at most 33 robots"}},
      {"random_too_many",
       "[workspace]\nwidth_m = 1000.0\nheight_m = 1000.0\n[robots]\nlayout = \"random\"\ncount = 30000\n"
       "box_x1_m = 900.0\nbox_y1_m = 900.0\n",
       {"@", "robots.count", "30000 robots in a random layout: at most 20000", "O(n^2)"}},
      {"random_box_outside",
       "[robots]\nlayout = \"random\"\ncount = 10\nbox_x1_m = 50.0\n",
       {"@", "robots.box_x0_m", "not inside the free region"}},
      {"random_box_tiny",
       "[robots]\nlayout = \"random\"\ncount = 1\nbox_x1_m = 1.1\n",
       {"@", "robots.box_x1_m", "smaller than one robot"}},
      {"radius_float_precision",
       "[workspace]\nwidth_m = 9000.0\nheight_m = 9000.0\n[robots]\nradius_m = 0.5\n",
       {"@", "robots.radius_m", "32-bit floats", "at least 1e-4 of the workspace's largest side (0.9 m)"}},
      {"object_outside",
       "[object]\nkind = \"rectangle\"\nx_m = -5.0\n",
       {"@", "object.x_m", "outside the free region"}},
      {"pivot_outside", "[object]\npivot_y_m = 30.0\n", {"@", "object.pivot_x_m", "outside the workspace"}},
      {"too_many_steps",
       "[physics]\ndt_s = 1e-05\n[run]\nduration_s = 1e6\n",
       {"@", "run.duration_s", "more than 1e9 steps"}},
  };
  expect_all_refused(cases);
}

// The key named is the one set last: an override (as a sweep sets robots.count) over the file's
// grid keys, named where it was set.
TEST(ScenarioBounds, GridIntoTheWallByOverride) {
  const std::string path = test::put(dir() + "/grid_override.toml", "[robots]\ngrid_y0_m = 16.0\n");
  test::expect_refused(
      [&] {
        load_scenario_file(path, {"run.seed=3", "robots.count=200"});
      },
      path, {"--set robots.count=200:1: field 'robots.count': row 17 of the grid", "reaches y = 22.4 m"},
      "override_after_file");
  test::expect_refused(
      [&] { load_scenario("door", {"robots.count=200"}); }, "",
      {"--set robots.count=200:1: field 'robots.count': row 17 of the grid", "reaches y = 22.4 m, beyond"},
      "override_on_builtin");
  // The largest grid that fits is accepted: 12 columns x 12 rows of the door, up to y = 20.4 m.
  EXPECT_NO_THROW(load_scenario("door", {"robots.count=144"}));
  EXPECT_NO_THROW(load_scenario("door", {"robots.count=200", "robots.grid_columns=17"}));
}

// The limits must not refuse what the project ships.
TEST(ScenarioBounds, BuiltinsStillValidate) {
  ASSERT_FALSE(builtin_scenarios().empty());
  for (const auto& b : builtin_scenarios()) EXPECT_NO_THROW(load_scenario(b.name)) << b.name;
  // The limit itself is allowed (a grid of 200,000 small robots in a large workspace).
  EXPECT_NO_THROW(
      load_scenario_text("[workspace]\nwidth_m = 600.0\nheight_m = 600.0\n[robots]\ncount = 200000\n"
                         "radius_m = 0.5\ngrid_x0_m = 1.0\ngrid_y0_m = 1.0\ngrid_columns = 400\ngrid_pitch_m = 1.0\n",
                         "limit.toml"));
  // A grid whose last robot stands exactly on the free region's edge (x = 9.8 m) is accepted.
  EXPECT_NO_THROW(
      load_scenario_text("[workspace]\nwidth_m = 10.0\nheight_m = 10.0\n[robots]\ncount = 24\ngrid_x0_m = 1.0\n"
                         "grid_y0_m = 1.0\ngrid_columns = 12\ngrid_pitch_m = 0.8\n[object]\nkind = \"none\"\n",
                         "edge.toml"));
  // A pitch a hair under the diameter (within what the solver resolves) is still accepted.
  EXPECT_NO_THROW(load_scenario_text("[robots]\ngrid_pitch_m = 0.38\n", "slop.toml"));
}

}  // namespace
}  // namespace gs
