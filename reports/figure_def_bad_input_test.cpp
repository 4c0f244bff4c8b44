// SPDX-License-Identifier: MIT
// The bad-input catalogue for figure definitions: load_figure_spec_file() refuses
// every malformed file with gs::Error naming the file, the line, the key and the reason.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/testing/bad_input.h"
#include "reports/figure_def.h"

namespace gs::reports {
namespace {

using test::garbage;

// Lines 1-3: [figure]; a run from line 4; a panel with one series from line 8.
const std::string kFig = "[figure]\nname = \"f\"\ntitle = \"F\"\n";
const std::string kRun = "[[run]]\nid = \"a\"\nscenario = \"door\"\nseed_count = 2\n";
const std::string kPanel =
    "[[panel]]\nx_label = \"t\"\ny_label = \"y\"\n  [[panel.series]]\n  run = \"a\"\n  y = \"tilt_deg\"\n";

// A contact sheet: lines 1-3 [figure] with kind = "sheet"; a run from line 4; [sheet] from
// line 7; one [[sheet.row]] from line 9.
const std::string kSheetFig = "[figure]\nname = \"s\"\nkind = \"sheet\"\n";
const std::string kSheetRun = "[[run]]\nid = \"a\"\nscenario = \"door\"\n";
const std::string kSheet = "[sheet]\nfractions = [0, 1]\n";
const std::string kRow = "[[sheet.row]]\nrun = \"a\"\n";
/// kSheetFig + kSheetRun + "[sheet]" with `keys` (lines 8...) + kRow.
std::string sheet_with(const std::string& keys) { return kSheetFig + kSheetRun + "[sheet]\n" + keys + kRow; }

const std::string& dir() {
  static const std::string d = test::temp_dir("figbad");
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  return test::put(dir() + "/" + name + ".toml", text);
}

void load(const std::string& path) { load_figure_spec_file(path); }

std::string values(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(i);
  return s + "]";
}

TEST(FigureBadInput, Catalogue) {
  ASSERT_EQ(load_figure_spec_file(write("good", kFig + kRun + kPanel)).runs.size(), 1u);
  ASSERT_EQ(load_figure_spec_file(write("good_sheet", kSheetFig + kSheetRun + kSheet + kRow)).sheet.rows.size(), 1u);
  const std::vector<test::BadInput> cases = {
      // truncated
      {"truncated_string", "[figure]\nname = \"f", {"@:2: field 'figure.name': "}},
      {"truncated_after_run", kFig + kRun, {"@:", "field 'panel'", "at least one [[panel]]"}},
      {"truncated_series",
       kFig + kRun + "[[panel]]\nx_label = \"t\"\n  [[panel.series]]\n  run = ",
       {"@:11: field 'panel[1].series[1].run': "}},
      // wrong types
      {"width_text",
       "[figure]\nname = \"f\"\nwidth_pt = \"wide\"\n" + kRun + kPanel,
       {"@:3:", "field 'figure.width_pt'", "must be a number"}},
      {"share_x_number",
       "[figure]\nname = \"f\"\nshare_x = 1\n" + kRun + kPanel,
       {"@:3:", "field 'figure.share_x'", "must be true or false"}},
      {"run_not_table", "run = 3\n" + kFig + kPanel, {"@:1:", "field 'run'", "array of tables"}},
      {"seeds_text",
       kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseeds = [\"x\"]\n" + kPanel,
       {"@:7:", "field 'run[1].seeds'", "non-negative integers"}},
      {"bad_colour",
       kFig + kRun + kPanel + "  color = \"ultraviolet\"\n",
       {"@:14:", "field 'panel[1].series[1].color'"}},
      {"unknown_column",
       kFig + kRun + "[[panel]]\n  [[panel.series]]\n  run = \"a\"\n  y = \"flux\"\n",
       {"@:11:", "y", "unknown column 'flux'"}},
      {"unknown_key", kFig + "colour = 1\n" + kRun + kPanel, {"@:4:", "colour", "unknown key"}},
      // NaN and infinity
      {"width_nan",
       "[figure]\nname = \"f\"\nwidth_pt = nan\n" + kRun + kPanel,
       {"@:3:", "field 'figure.width_pt'", "finite"}},
      {"hline_inf", kFig + kRun + kPanel + "  [[panel.hline]]\n  value = inf\n", {"@:15:", "value", "finite"}},
      {"sweep_value_nan",
       kFig + "[[sweep]]\nid = \"s\"\nscenario = \"door\"\nparameter = \"controller.torque.C\"\nvalues = [0.5, nan]\n" +
           "[[panel]]\n  [[panel.series]]\n  sweep = \"s\"\n  y = \"tilt_deg\"\n",
       {"@:8:", "field 'sweep[1].values'", "finite numbers"}},
      // negative sizes
      {"width_negative",
       "[figure]\nname = \"f\"\nwidth_pt = -560\n" + kRun + kPanel,
       {"@:3:", "field 'figure.width_pt'", "[100, 5000]"}},
      {"line_width_negative", kFig + kRun + kPanel + "  width = -1\n", {"@:14:", "width", "must be positive"}},
      {"quick_duration_negative",
       "[figure]\nname = \"f\"\nquick_duration_s = -8\n" + kRun + kPanel,
       {"@:3:", "figure.quick_duration_s", "must be positive"}},
      {"seed_negative",
       kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseeds = [-1]\n" + kPanel,
       {"@:7:", "run[1].seeds", "non-negative"}},
      // counts of 0 and 10^7
      {"seed_count_zero",
       kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseed_count = 0\n" + kPanel,
       {"@:7:", "field 'run[1].seed_count'", "[1, 10000]"}},
      {"seed_count_1e7",
       kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseed_count = 10000000\n" + kPanel,
       {"@:7:", "field 'run[1].seed_count'", "[1, 10000]"}},
      {"sweep_values_times_seeds",
       kFig +
           "[[sweep]]\nid = \"s\"\nscenario = \"door\"\nparameter = \"controller.torque.C\"\nseed_count = "
           "10000\nvalues = " +
           values(20) + "\n[[panel]]\n  [[panel.series]]\n  sweep = \"s\"\n  y = \"tilt_deg\"\n",
       {"@:9:", "field 'sweep[1].values'", "20 values x 10000 seeds", "100000 simulations"}},
      {"runs_times_seeds",
       [] {
         std::string t = kFig;
         for (int i = 0; i < 11; ++i)
           t += "[[run]]\nid = \"r" + std::to_string(i) + "\"\nscenario = \"door\"\nseed_count = 10000\n";
         return t + kPanel;
       }(),
       {"@:44:", "field 'run[11].seed_count'", "past 100000 simulations"}},
      {"no_runs", kFig + kPanel, {"@:", "field 'run'", "at least one [[run]]"}},
      // times going backwards: an axis or a statistic's time window that ends before it starts
      {"x_range_backwards",
       kFig + kRun + "[[panel]]\nx_min = 30\nx_max = 0\n  [[panel.series]]\n  run = \"a\"\n  y = \"tilt_deg\"\n",
       {"@:10:", "field 'panel[1].x_max'", "must be greater than x_min"}},
      {"window_backwards",
       kFig + "[[sweep]]\nid = \"s\"\nscenario = \"door\"\nparameter = \"controller.torque.C\"\nvalues = [0.5]\n" +
           "[[panel]]\n  [[panel.series]]\n  sweep = \"s\"\n  y = \"tilt_deg\"\n  from_s = 8\n  to_s = 2\n",
       {"@:14:", "field 'panel[1].series[1].to_s'", "must be greater than from_s"}},
      // duplicate ids
      {"duplicate_run_id", kFig + kRun + kRun + kPanel, {"@:9:", "field 'run[2].id'", "id 'a' is used twice"}},
      {"unknown_run",
       kFig + kRun + "[[panel]]\n  [[panel.series]]\n  run = \"b\"\n  y = \"tilt_deg\"\n",
       {"@:10:", "run", "no [[run]] has id 'b'"}},
      {"duplicate_toml_key",
       "[figure]\nname = \"f\"\nname = \"g\"\n" + kRun + kPanel,
       {"@:3: field 'figure.name': ", "name"}},
      {"syntax_in_second_series",
       kFig + kRun + kPanel + "  [[panel.series]]\n  run = \"a\"\n  y = tilt_deg\n",
       {"@:16: field 'panel[1].series[2].y': "}},
      {"syntax_in_second_run",
       kFig + kRun + "[[run]]\nid = \"b\"\nscenario = \"door\"\nseed_count = 2 2\n" + kPanel,
       {"@:11: field 'run[2].seed_count': "}},
      // contact sheets (kind = "sheet"): unknown keys, wrong types, bad values, keys of the other kind
      {"kind_unknown",
       "[figure]\nname = \"s\"\nkind = \"movie\"\n" + kSheetRun + kSheet + kRow,
       {"@:3: field 'figure.kind': 'movie' is neither \"plot\" nor \"sheet\""}},
      {"kind_number",
       "[figure]\nname = \"s\"\nkind = 6\n" + kSheetRun + kSheet + kRow,
       {"@:3: field 'figure.kind': must be a string"}},
      {"sheet_unknown_key",
       kSheetFig + kSheetRun + kSheet + "times = [3]\n" + kRow,
       {"@:9: field 'sheet.times': unknown key"}},
      {"sheet_row_unknown_key",
       kSheetFig + kSheetRun + kSheet + kRow + "colour = \"red\"\n",
       {"@:11: field 'sheet.row[1].colour': unknown key"}},
      {"sheet_tile_text",
       sheet_with("tile_width_px = \"wide\"\nfractions = [0]\n"),
       {"@:8: field 'sheet.tile_width_px': must be a number"}},
      {"sheet_tile_fraction",
       sheet_with("tile_height_px = 90.5\nfractions = [0]\n"),
       {"@:8: field 'sheet.tile_height_px': must be an integer in [16, 4096]"}},
      {"sheet_tile_negative",
       sheet_with("tile_width_px = -640\nfractions = [0]\n"),
       {"@:8: field 'sheet.tile_width_px': must be an integer in [16, 4096]"}},
      {"sheet_tile_huge",
       sheet_with("tile_width_px = 100000\nfractions = [0]\n"),
       {"@:8: field 'sheet.tile_width_px': must be an integer in [16, 4096]"}},
      {"sheet_too_many_pixels",
       sheet_with("tile_width_px = 4096\ntile_height_px = 4096\ntimes_s = " + values(10) + "\n"),
       {"@:11: field 'sheet.row[1].run': the sheet would be 41048 x 4112 pixels, more than 100 million"}},
      {"sheet_fraction_above_1",
       sheet_with("fractions = [0, 1.5]\n"),
       {"@:8: field 'sheet.fractions': 1.5 is not a finite number in [0, 1] (of the run's length)"}},
      {"sheet_fraction_nan",
       sheet_with("fractions = [nan]\n"),
       {"@:8: field 'sheet.fractions': nan is not a finite number"}},
      {"sheet_time_negative",
       sheet_with("times_s = [5, -1]\n"),
       {"@:8: field 'sheet.times_s': -1 is not a finite number (seconds, >= 0)"}},
      {"sheet_time_inf", sheet_with("times_s = [inf]\n"), {"@:8: field 'sheet.times_s': inf is not a finite number"}},
      {"sheet_time_text",
       sheet_with("times_s = [\"end\"]\n"),
       {"@:8: field 'sheet.times_s': must be an array of numbers"}},
      {"sheet_times_not_array",
       sheet_with("times_s = 3\n"),
       {"@:8: field 'sheet.times_s': must be an array of numbers"}},
      {"sheet_times_65",
       sheet_with("times_s = " + values(65) + "\n"),
       {"@:8: field 'sheet.times_s': has 65 entries; at most 64"}},
      {"sheet_times_and_switches_65",
       sheet_with("times_s = " + values(60) + "\ntarget_switches = 5\n"),
       {"@:7: field 'sheet.times_s': 65 times (times_s, fractions and target_switches); at most 64"}},
      {"sheet_switches_negative",
       sheet_with("target_switches = -1\n"),
       {"@:8: field 'sheet.target_switches': must be an integer in [0, 64]"}},
      {"sheet_switches_fraction",
       sheet_with("target_switches = 1.5\n"),
       {"@:8: field 'sheet.target_switches': must be an integer in [0, 64]"}},
      {"sheet_switch_gap_1",
       sheet_with("target_switches = 2\nswitch_min_gap = 1\n"),
       {"@:9: field 'sheet.switch_min_gap': must be in [0, 1) (a fraction of the run's length)"}},
      {"sheet_switch_gap_alone",
       sheet_with("fractions = [0]\nswitch_min_gap = 0.1\n"),
       {"@:9: field 'sheet.switch_min_gap': only used with target_switches > 0 or frames = \"mode-switches\""}},
      {"sheet_frames_unknown",
       sheet_with("frames = \"switches\"\n"),
       {"@:8: field 'sheet.frames': must be \"mode-switches\" (or absent"}},
      {"sheet_frames_with_fractions",
       sheet_with("fractions = [0, 1]\nframes = \"mode-switches\"\n"),
       {"@:8: field 'sheet.fractions': not used with frames = \"mode-switches\" (the run gives the times)"}},
      {"sheet_frames_with_switches",
       sheet_with("frames = \"mode-switches\"\ntarget_switches = 2\n"),
       {"@:9: field 'sheet.target_switches': not used with frames = \"mode-switches\""}},
      {"sheet_max_frames_alone",
       sheet_with("fractions = [0]\nmax_frames = 4\n"),
       {"@:9: field 'sheet.max_frames': only used with frames = \"mode-switches\""}},
      {"sheet_max_frames_1",
       sheet_with("frames = \"mode-switches\"\nmax_frames = 1\n"),
       {"@:9: field 'sheet.max_frames': must be an integer in [2, 64]"}},
      {"sheet_round_negative",
       sheet_with("fractions = [0]\nround_s = -1\n"),
       {"@:9: field 'sheet.round_s': must be >= 0 (0: not rounded)"}},
      {"sheet_round_text",
       sheet_with("fractions = [0]\nround_s = \"1 s\"\n"),
       {"@:9: field 'sheet.round_s': must be a number"}},
      {"sheet_no_times", sheet_with(""), {"@:7: field 'sheet.times_s': a sheet needs at least one time"}},
      {"sheet_no_rows",
       kSheetFig + kSheetRun + kSheet,
       {"@:7: field 'sheet.row': at least one [[sheet.row]] is required"}},
      {"sheet_rows_not_tables",
       kSheetFig + kSheetRun + kSheet + "row = 3\n",
       {"@:9: field 'sheet.row': must be an array of tables"}},
      {"sheet_row_unknown_run",
       kSheetFig + kSheetRun + kSheet + "[[sheet.row]]\nrun = \"b\"\n",
       {"@:10: field 'sheet.row[1].run': no [[run]] has id 'b'"}},
      {"sheet_row_without_run",
       kSheetFig + kSheetRun + kSheet + "[[sheet.row]]\nlabel = \"x\"\n",
       {"@:9: field 'sheet.row[1].run': is required"}},
      {"sheet_row_label_number",
       kSheetFig + kSheetRun + kSheet + kRow + "label = 3\n",
       {"@:11: field 'sheet.row[1].label': must be a string"}},
      {"sheet_run_on_no_row",
       kSheetFig + kSheetRun + "[[run]]\nid = \"b\"\nscenario = \"door\"\n" + kSheet + kRow,
       {"@:7: field 'run[2].id': run 'b' is on no [[sheet.row]]"}},
      {"sheet_two_seeds",
       kSheetFig + kSheetRun + "seeds = [1, 2]\n" + kSheet + kRow,
       {"@:7: field 'run[1].seeds': a contact sheet's row shows one simulation: give at most one seed"}},
      {"sheet_seed_count_2",
       kSheetFig + kSheetRun + "seed_count = 2\n" + kSheet + kRow,
       {"@:7: field 'run[1].seed_count': a contact sheet's row shows one simulation"}},
      {"sheet_no_runs", kSheetFig + kSheet + kRow, {"@:", "field 'run': at least one [[run]] is required"}},
      {"sheet_missing",
       kSheetFig + kSheetRun,
       {"@:", "field 'sheet': a contact sheet (kind = \"sheet\") needs a [sheet] table"}},
      {"sheet_not_table", "sheet = 3\n" + kSheetFig + kSheetRun, {"@:1: field 'sheet': must be a table ([sheet])"}},
      {"sheet_with_panel",
       kSheetFig + kSheetRun + kSheet + kRow + kPanel,
       {"@:11: field 'panel': a contact sheet (kind = \"sheet\") has no [[panel]]s"}},
      {"sheet_with_sweep",
       kSheetFig + "[[sweep]]\nid = \"s\"\nscenario = \"door\"\nparameter = \"controller.torque.C\"\nvalues = [0.5]\n" +
           kSheet + kRow,
       {"@:4: field 'sweep': a contact sheet (kind = \"sheet\") has no [[sweep]]s"}},
      {"sheet_with_width_pt",
       "[figure]\nname = \"s\"\nkind = \"sheet\"\nwidth_pt = 560\n" + kSheetRun + kSheet + kRow,
       {"@:4: field 'figure.width_pt': a contact sheet (kind = \"sheet\") does not take this key; plots only"}},
      {"sheet_with_quick_seeds",
       "[figure]\nname = \"s\"\nkind = \"sheet\"\nquick_seeds = 1\n" + kSheetRun + kSheet + kRow,
       {"@:4: field 'figure.quick_seeds': a contact sheet (kind = \"sheet\") does not take this key"}},
      {"plot_with_sheet",
       kFig + kRun + kPanel + kSheet,
       {"@:14: field 'sheet': only a contact sheet (figure.kind = \"sheet\") takes a [sheet] table"}},
      {"sheet_syntax", kSheetFig + kSheetRun + "[sheet]\nround_s = 1 1\n" + kRow, {"@:8: field 'sheet.round_s': "}},
      // binary garbage and an empty file
      {"garbage_nul", garbage(2000, 1, 3), {"@:1:", "NUL byte"}},
      {"garbage", garbage(2000, 2), {"@:1:"}},
      {"empty", "", {"@:", "field 'figure'", "a [figure] table is required"}},
  };
  test::expect_all_refused(cases, dir(), ".toml", load);
}

TEST(FigureBadInput, HugeFileIsRefusedBeforeReading) {
  test::expect_1gb_file_refused(dir() + "/sparse_1gb.toml", "[figure]\nname = \"f\" # ", load,
                                {"@", "larger than the 4194304 byte limit"});
}

}  // namespace
}  // namespace gs::reports
