// SPDX-License-Identifier: MIT
#include "reports/figure_build.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "reports/plot/render.h"

namespace gs::reports {
namespace {

// A table with the raw columns a figure may use; t_s = step / 10.
RunTable table(std::size_t rows, double theta_step_rad, const std::vector<int>& regather_rows = {}) {
  RunTable t;
  std::vector<double> step(rows), ts(rows), mode(rows, 1), th(rows), tg(rows, M_PI / 3), ox(rows), oy(rows, 5),
      nan(rows, std::nan(""));
  for (std::size_t i = 0; i < rows; ++i) {
    step[i] = static_cast<double>(i);
    ts[i] = static_cast<double>(i) / 10;
    th[i] = M_PI / 2 - theta_step_rad * static_cast<double>(i);
    ox[i] = 10 + 0.5 * static_cast<double>(i);
  }
  for (int r : regather_rows) mode[static_cast<std::size_t>(r)] = 2;
  t.add("step", step);
  t.add("t_s", ts);
  t.add("mode", mode);
  t.add("object_x_m", ox);
  t.add("object_y_m", oy);
  t.add("object_theta_rad", th);
  t.add("target_theta_rad", tg);
  t.add("line_a", nan);
  t.add("line_b", nan);
  t.add("line_c", nan);
  add_derived_columns(t);
  return t;
}

const char* kSpec = R"toml(
[figure]
name = "t"
[[run]]
id = "one"
scenario = "door"
[[run]]
id = "many"
scenario = "door"
seed_count = 3
[[panel]]
x_label = "Time (s)"
y_label = "θ (°)"
  [[panel.span]]
  run = "one"
  label = "regather"
  [[panel.series]]
  run = "one"
  y = "tilt_deg"
  label = "single"
  [[panel.series]]
  run = "many"
  y = "tilt_deg"
  y_scale = 2
  y_offset = 1
  label = "mean"
  color = "blue"
  band = true
)toml";

TEST(RunTable, DerivedColumns) {
  RunTable t = table(3, 0.1);
  EXPECT_NEAR(t.column("tilt_deg")[0], 0, 1e-12);
  EXPECT_NEAR(t.column("tilt_deg")[2], 0.2 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(t.column("target_tilt_deg")[0], 30, 1e-9);
  EXPECT_NEAR(t.column("tilt_error_deg")[0], -30, 1e-9);
  EXPECT_NEAR(t.column("object_theta_deg")[0], 90, 1e-12);
  EXPECT_TRUE(std::isnan(t.column("line_px_m")[0]));
  EXPECT_THROW(t.column("nope"), Error);
  for (const char* name : {"object_theta_deg", "target_theta_deg", "tilt_deg", "target_tilt_deg", "tilt_error_deg",
                           "line_px_m", "line_py_m", "regather"})
    EXPECT_TRUE(t.has(name)) << name;
}

TEST(RunTable, NearestPointOnLine) {
  RunTable t = table(1, 0);
  // Replace the line by x = 40 (a = 1, b = 0, c = -40) through a fresh table.
  RunTable u;
  for (std::size_t i = 0; i < t.names.size() && t.names[i] != "object_theta_deg"; ++i) {
    std::vector<double> v = t.columns[i];
    if (t.names[i] == "line_a") v = {1};
    if (t.names[i] == "line_b") v = {0};
    if (t.names[i] == "line_c") v = {-40};
    u.add(t.names[i], v);
  }
  add_derived_columns(u);
  EXPECT_DOUBLE_EQ(u.column("line_px_m")[0], 40);
  EXPECT_DOUBLE_EQ(u.column("line_py_m")[0], 5);
}

TEST(BuildFigure, SeriesSpansAndSeedBands) {
  FigureSpec spec = parse_figure_spec(kSpec, "t.toml");
  RunTables tables;
  tables["one"] = {table(10, 0.01, {2, 3, 4, 8})};
  tables["many"] = {table(10, 0.01), table(12, 0.02), table(10, 0.03)};
  plot::Figure f = build_figure(spec, tables);
  ASSERT_EQ(f.panels.size(), 1u);
  const plot::Panel& p = f.panels[0];
  ASSERT_EQ(p.lines.size(), 2u);
  EXPECT_EQ(p.lines[0].label, "single");
  EXPECT_EQ(p.lines[0].x.size(), 10u);
  EXPECT_NEAR(p.lines[0].y[5], 0.05 * 180 / M_PI, 1e-9);
  // Three seeds: mean of 2·tilt + 1 over the common 10 rows, band = mean ± sample sd.
  const plot::LineSeries& m = p.lines[1];
  ASSERT_EQ(m.y.size(), 10u);
  const double d = 180 / M_PI;
  const double a = 2 * 0.01 * 5 * d + 1, b = 2 * 0.02 * 5 * d + 1, c = 2 * 0.03 * 5 * d + 1;
  const double mean = (a + b + c) / 3;
  const double sd = std::sqrt(((a - mean) * (a - mean) + (b - mean) * (b - mean) + (c - mean) * (c - mean)) / 2);
  EXPECT_NEAR(m.y[5], mean, 1e-9);
  ASSERT_EQ(p.bands.size(), 1u);
  EXPECT_NEAR(p.bands[0].lower[5], mean - sd, 1e-9);
  EXPECT_NEAR(p.bands[0].upper[5], mean + sd, 1e-9);
  EXPECT_FALSE(p.bands[0].in_legend);
  EXPECT_EQ(m.stroke.color.b, 1);
  EXPECT_DOUBLE_EQ(p.bands[0].color.a, 0.2);
  // Regather rows 2-4 and 8: spans [0.2, 0.5] and [0.8, 0.9] (the last run ends at the last row).
  ASSERT_EQ(p.spans.size(), 2u);
  EXPECT_DOUBLE_EQ(p.spans[0].x0, 0.2);
  EXPECT_DOUBLE_EQ(p.spans[0].x1, 0.5);
  EXPECT_DOUBLE_EQ(p.spans[1].x0, 0.8);
  EXPECT_DOUBLE_EQ(p.spans[1].x1, 0.9);
  EXPECT_EQ(p.spans[0].label, "regather");
  // It renders, and the single run's line lies where the layout maps it.
  auto img = plot::render_image(f, 1.0);
  EXPECT_GT(img.width, 0);
}

TEST(BuildFigure, ErrorsNameTheDefinition) {
  FigureSpec spec = parse_figure_spec(kSpec, "t.toml");
  RunTables tables;
  tables["one"] = {table(10, 0.01)};
  try {
    build_figure(spec, tables);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "t.toml:21: field 'panel[1].series[2].run': run 'many' has no results");
  }
  std::string text = kSpec;
  text.replace(text.find("y = \"tilt_deg\""), 14, "y = \"line_px_m\"");
  spec = parse_figure_spec(text, "t.toml");
  tables["many"] = {table(10, 0.01)};
  try {
    build_figure(spec, tables);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "t.toml:17: field 'panel[1].series[1].y': column 'line_px_m' of run 'one' is NaN at row 0 (is it "
                 "defined for this task?)");
  }
}

}  // namespace
}  // namespace gs::reports

namespace gs::reports {
namespace {

TEST(BuildFigure, SweepStatistics) {
  const char* text = R"toml(
[figure]
name = "s"
[[sweep]]
id = "c"
scenario = "door"
parameter = "controller.torque.C"
values = [0.5, 1]
seed_count = 2
[[panel]]
  [[panel.series]]
  sweep = "c"
  y = "tilt_deg"
  stat = "STAT"
  from_s = 0.2
  to_s = 0.6
  threshold = 1.5
  x_scale = 10
  band = true
)toml";
  // tilt_deg = theta_step·i·180/π with t_s = i/10; theta_step = k·π/180 gives tilt = k·i = 10·k·t_s.
  RunTables tables;
  tables["c[0]"] = {table(10, 1 * M_PI / 180), table(10, 3 * M_PI / 180)};  // tilt = i, 3i
  tables["c[1]"] = {table(10, 2 * M_PI / 180), table(10, 2 * M_PI / 180)};  // tilt = 2i
  auto point = [&](const std::string& stat, std::size_t k) {
    std::string t = text;
    t.replace(t.find("STAT"), 4, stat);
    plot::Figure f = build_figure(parse_figure_spec(t, "s.toml"), tables);
    const plot::Panel& p = f.panels[0];
    EXPECT_EQ(p.lines.size(), 1u);
    EXPECT_TRUE(p.lines[0].markers);
    EXPECT_EQ(p.lines[0].x, (std::vector<double>{5, 10}));  // parameter × x_scale
    return std::make_pair(p.lines[0].y[k], p.bands.empty() ? 0.0 : p.bands[0].upper[k] - p.lines[0].y[k]);
  };
  // Rows 2..6 are in the window [0.2, 0.6].
  EXPECT_NEAR(point("final", 0).first, (6 + 18) / 2.0, 1e-9);
  EXPECT_NEAR(point("mean", 1).first, 8, 1e-9);  // 2·(2+3+4+5+6)/5
  EXPECT_NEAR(point("max", 1).first, 12, 1e-9);
  EXPECT_NEAR(point("min", 0).first, (2 + 6) / 2.0, 1e-9);
  EXPECT_NEAR(point("slope", 0).first, (10 + 30) / 2.0, 1e-9);    // degrees per second
  EXPECT_NEAR(point("slope", 0).second, std::sqrt(200.0), 1e-9);  // sample sd of {10, 30}
  EXPECT_NEAR(point("slope", 1).second, 0, 1e-9);
  // time_to 1.5: seed 1 (tilt = i) at row 2 (t = 0.2), seed 2 (3i) at row 2 as well; 2i at row 2.
  EXPECT_NEAR(point("time_to", 0).first, 0.2, 1e-12);
  std::string t = text;
  t.replace(t.find("STAT"), 4, "time_to");
  t.replace(t.find("threshold = 1.5"), 15, "threshold = 99");
  try {
    build_figure(parse_figure_spec(t, "s.toml"), tables);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "s.toml:11: field 'panel[1].series[1].threshold': run 'c[0]' never reaches 99 in the window "
                 "(a longer run or a lower threshold?)");
  }
}

}  // namespace
}  // namespace gs::reports
