// SPDX-License-Identifier: MIT
// The bad-input catalogue for figure definitions (issue 9): load_figure_spec_file() refuses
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
const std::string kPanel = "[[panel]]\nx_label = \"t\"\ny_label = \"y\"\n  [[panel.series]]\n  run = \"a\"\n  y = \"tilt_deg\"\n";

const std::string& dir() {
  static const std::string d = test::temp_dir("figbad");
  return d;
}

std::string write(const std::string& name, const std::string& text) { return test::put(dir() + "/" + name + ".toml", text); }

void load(const std::string& path) { load_figure_spec_file(path); }

std::string values(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(i);
  return s + "]";
}

TEST(FigureBadInput, Catalogue) {
  ASSERT_EQ(load_figure_spec_file(write("good", kFig + kRun + kPanel)).runs.size(), 1u);
  const std::vector<test::BadInput> cases = {
      // truncated
      {"truncated_string", "[figure]\nname = \"f", {"@:2: field 'figure.name': "}},
      {"truncated_after_run", kFig + kRun, {"@:", "field 'panel'", "at least one [[panel]]"}},
      {"truncated_series", kFig + kRun + "[[panel]]\nx_label = \"t\"\n  [[panel.series]]\n  run = ", {"@:11: field 'panel[1].series[1].run': "}},
      // wrong types
      {"width_text", "[figure]\nname = \"f\"\nwidth_pt = \"wide\"\n" + kRun + kPanel, {"@:3:", "field 'figure.width_pt'", "must be a number"}},
      {"share_x_number", "[figure]\nname = \"f\"\nshare_x = 1\n" + kRun + kPanel, {"@:3:", "field 'figure.share_x'", "must be true or false"}},
      {"run_not_table", "run = 3\n" + kFig + kPanel, {"@:1:", "field 'run'", "array of tables"}},
      {"seeds_text", kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseeds = [\"x\"]\n" + kPanel, {"@:7:", "field 'run[1].seeds'", "non-negative integers"}},
      {"bad_colour", kFig + kRun + kPanel + "  color = \"ultraviolet\"\n", {"@:14:", "field 'panel[1].series[1].color'"}},
      {"unknown_column", kFig + kRun + "[[panel]]\n  [[panel.series]]\n  run = \"a\"\n  y = \"flux\"\n", {"@:11:", "y", "unknown column 'flux'"}},
      {"unknown_key", kFig + "colour = 1\n" + kRun + kPanel, {"@:4:", "colour", "unknown key"}},
      // NaN and infinity
      {"width_nan", "[figure]\nname = \"f\"\nwidth_pt = nan\n" + kRun + kPanel, {"@:3:", "field 'figure.width_pt'", "finite"}},
      {"hline_inf", kFig + kRun + kPanel + "  [[panel.hline]]\n  value = inf\n", {"@:15:", "value", "finite"}},
      {"sweep_value_nan", kFig + "[[sweep]]\nid = \"s\"\nscenario = \"door\"\nparameter = \"controller.C\"\nvalues = [0.5, nan]\n" +
                              "[[panel]]\n  [[panel.series]]\n  sweep = \"s\"\n  y = \"tilt_deg\"\n",
       {"@:8:", "field 'sweep[1].values'", "finite numbers"}},
      // negative sizes
      {"width_negative", "[figure]\nname = \"f\"\nwidth_pt = -560\n" + kRun + kPanel, {"@:3:", "field 'figure.width_pt'", "[100, 5000]"}},
      {"line_width_negative", kFig + kRun + kPanel + "  width = -1\n", {"@:14:", "width", "must be positive"}},
      {"quick_duration_negative", "[figure]\nname = \"f\"\nquick_duration_s = -8\n" + kRun + kPanel, {"@:3:", "figure.quick_duration_s", "must be positive"}},
      {"seed_negative", kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseeds = [-1]\n" + kPanel, {"@:7:", "run[1].seeds", "non-negative"}},
      // counts of 0 and 10^7
      {"seed_count_zero", kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseed_count = 0\n" + kPanel, {"@:7:", "field 'run[1].seed_count'", "[1, 10000]"}},
      {"seed_count_1e7", kFig + "[[run]]\nid = \"a\"\nscenario = \"door\"\nseed_count = 10000000\n" + kPanel, {"@:7:", "field 'run[1].seed_count'", "[1, 10000]"}},
      {"sweep_values_times_seeds", kFig + "[[sweep]]\nid = \"s\"\nscenario = \"door\"\nparameter = \"controller.C\"\nseed_count = 10000\nvalues = " +
                                       values(20) + "\n[[panel]]\n  [[panel.series]]\n  sweep = \"s\"\n  y = \"tilt_deg\"\n",
       {"@:9:", "field 'sweep[1].values'", "20 values x 10000 seeds", "100000 simulations"}},
      {"runs_times_seeds", [] {
         std::string t = kFig;
         for (int i = 0; i < 11; ++i)
           t += "[[run]]\nid = \"r" + std::to_string(i) + "\"\nscenario = \"door\"\nseed_count = 10000\n";
         return t + kPanel;
       }(),
       {"@:44:", "field 'run[11].seed_count'", "past 100000 simulations"}},
      {"no_runs", kFig + kPanel, {"@:", "field 'run'", "at least one [[run]]"}},
      // times going backwards: an axis or a statistic's time window that ends before it starts
      {"x_range_backwards", kFig + kRun + "[[panel]]\nx_min = 30\nx_max = 0\n  [[panel.series]]\n  run = \"a\"\n  y = \"tilt_deg\"\n",
       {"@:10:", "field 'panel[1].x_max'", "must be greater than x_min"}},
      {"window_backwards", kFig + "[[sweep]]\nid = \"s\"\nscenario = \"door\"\nparameter = \"controller.C\"\nvalues = [0.5]\n" +
                               "[[panel]]\n  [[panel.series]]\n  sweep = \"s\"\n  y = \"tilt_deg\"\n  from_s = 8\n  to_s = 2\n",
       {"@:14:", "field 'panel[1].series[1].to_s'", "must be greater than from_s"}},
      // duplicate ids
      {"duplicate_run_id", kFig + kRun + kRun + kPanel, {"@:9:", "field 'run[2].id'", "id 'a' is used twice"}},
      {"unknown_run", kFig + kRun + "[[panel]]\n  [[panel.series]]\n  run = \"b\"\n  y = \"tilt_deg\"\n", {"@:10:", "run", "no [[run]] has id 'b'"}},
      {"duplicate_toml_key", "[figure]\nname = \"f\"\nname = \"g\"\n" + kRun + kPanel, {"@:3: field 'figure.name': ", "name"}},
      {"syntax_in_second_series", kFig + kRun + kPanel + "  [[panel.series]]\n  run = \"a\"\n  y = tilt_deg\n",
       {"@:16: field 'panel[1].series[2].y': "}},
      {"syntax_in_second_run", kFig + kRun + "[[run]]\nid = \"b\"\nscenario = \"door\"\nseed_count = 2 2\n" + kPanel,
       {"@:11: field 'run[2].seed_count': "}},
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
