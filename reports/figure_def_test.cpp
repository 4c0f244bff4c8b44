// SPDX-License-Identifier: MIT
#include "reports/figure_def.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace gs::reports {
namespace {

const char* kGood = R"toml(
[figure]
name = "door"
title = "Door"

[[run]]
id = "a"
scenario = "door"
overrides = ["controller.torque.C=0.5"]
seed_count = 3

[[run]]
id = "b"
scenario = "door"
seeds = [7, 9]

[[panel]]
x_label = "Time (s)"
y_label = "θ (°)"
x_min = 0
x_max = 30
legend = "upper-left"
  [[panel.series]]
  run = "a"
  y = "tilt_deg"
  y_scale = 2
  y_offset = -1
  label = "C = L/2"
  color = "#ff0000"
  width = 2
  dash = "dashed"
  band = true
  [[panel.span]]
  run = "b"
  label = "regather"
  [[panel.hline]]
  value = 30
  label = "Goal"
)toml";

std::string error_of(const std::string& text) {
  try {
    parse_figure_spec(text, "fig.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(FigureSpec, ParsesAllFields) {
  FigureSpec f = parse_figure_spec(kGood, "fig.toml");
  EXPECT_EQ(f.name, "door");
  ASSERT_EQ(f.runs.size(), 2u);
  EXPECT_EQ(f.runs[0].overrides, std::vector<std::string>{"controller.torque.C=0.5"});
  EXPECT_EQ(f.runs[0].seeds, (std::vector<unsigned long long>{1, 2, 3}));
  EXPECT_EQ(f.runs[1].seeds, (std::vector<unsigned long long>{7, 9}));
  ASSERT_EQ(f.panels.size(), 1u);
  const PanelSpec& p = f.panels[0];
  EXPECT_EQ(p.y_label, "θ (°)");
  EXPECT_EQ(p.x_max, 30);
  EXPECT_FALSE(p.y_min.has_value());
  EXPECT_EQ(p.legend, plot::LegendPosition::upper_left);
  ASSERT_EQ(p.series.size(), 1u);
  const SeriesSpec& s = p.series[0];
  EXPECT_EQ(s.x.column, "t_s");  // the default x
  EXPECT_EQ(s.y.column, "tilt_deg");
  EXPECT_EQ(s.y.scale, 2);
  EXPECT_EQ(s.y.offset, -1);
  EXPECT_EQ(s.stroke.color.r, 1);
  EXPECT_EQ(s.stroke.width_pt, 2);
  EXPECT_EQ(s.stroke.dash, plot::Dash::dashed);
  EXPECT_TRUE(s.band);
  EXPECT_EQ(s.line, 23);  // the [[panel.series]] header
  ASSERT_EQ(p.spans.size(), 1u);
  EXPECT_EQ(p.spans[0].column, "regather");
  ASSERT_EQ(p.ref_lines.size(), 1u);
  EXPECT_EQ(p.ref_lines[0].value, 30);
}

TEST(FigureSpec, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of(replaced(kGood, "  dash = \"dashed\"", "  colour = \"red\"")),
            "fig.toml:31: field 'panel[1].series[1].colour': unknown key");
  EXPECT_EQ(error_of(replaced(kGood, "  run = \"a\"", "  run = \"zz\"")),
            "fig.toml:24: field 'panel[1].series[1].run': no [[run]] has id 'zz'");
  std::string e = error_of(replaced(kGood, "y = \"tilt_deg\"", "y = \"tilt\""));
  EXPECT_NE(e.find("fig.toml:25: field 'panel[1].series[1].y': unknown column 'tilt' (columns: step, t_s,"),
            std::string::npos)
      << e;
  e = error_of(replaced(kGood, "color = \"#ff0000\"", "color = \"purplish\""));
  EXPECT_NE(e.find("fig.toml:29: field 'panel[1].series[1].color': colour 'purplish' is not"), std::string::npos) << e;
  EXPECT_EQ(error_of(replaced(kGood, "x_max = 30", "x_max = -1")),
            "fig.toml:21: field 'panel[1].x_max': must be greater than x_min");
  EXPECT_EQ(error_of(replaced(kGood, "id = \"b\"", "id = \"a\"")),
            "fig.toml:13: field 'run[2].id': id 'a' is used twice");
  EXPECT_EQ(error_of(replaced(kGood, "seeds = [7, 9]", "seeds = [7, -9]")),
            "fig.toml:15: field 'run[2].seeds': must be non-negative integers");
  EXPECT_EQ(error_of(replaced(kGood, "width = 2", "width = \"wide\"")),
            "fig.toml:30: field 'panel[1].series[1].width': must be a number");
  EXPECT_EQ(error_of(replaced(kGood, "legend = \"upper-left\"", "legend = \"top\"")).substr(0, 41),
            "fig.toml:22: field 'panel[1].legend': leg");
  EXPECT_EQ(
      error_of(replaced(kGood, "overrides = [\"controller.torque.C=0.5\"]", "overrides = [\"controller.torque.C\"]")),
      "fig.toml:9: field 'run[1].overrides': 'controller.torque.C' is not key=value");
  EXPECT_EQ(error_of(replaced(kGood, "name = \"door\"", "name = \"a/b\"")),
            "fig.toml:3: field 'figure.name': must be a non-empty file name without '/', '\\' or spaces");
}

TEST(FigureSpec, PageSectionAndOrder) {
  const FigureSpec plain = parse_figure_spec(kGood, "fig.toml");
  EXPECT_EQ(plain.section, "beyond");  // the default: a new definition lands beyond the paper
  EXPECT_EQ(plain.order, 0);
  const FigureSpec f = parse_figure_spec(
      replaced(kGood, "title = \"Door\"", "title = \"Door\"\nsection = \"paper\"\norder = 11"), "fig.toml");
  EXPECT_EQ(f.section, "paper");
  EXPECT_EQ(f.order, 11);
  EXPECT_EQ(error_of(replaced(kGood, "title = \"Door\"", "title = \"Door\"\nsection = \"appendix\"")),
            "fig.toml:5: field 'figure.section': 'appendix' is neither \"paper\" nor \"beyond\"");
  EXPECT_EQ(error_of(replaced(kGood, "title = \"Door\"", "title = \"Door\"\norder = \"first\"")),
            "fig.toml:5: field 'figure.order': must be a number");
  // The paper's figures carry their figure numbers.
  for (const auto& [name, order] : std::vector<std::pair<const char*, double>>{
           {"fig2", 2}, {"fig3", 3}, {"fig4", 4}, {"fig5", 5}, {"fig8", 8}, {"rig_door", 11}}) {
    const FigureSpec b = load_figure_spec(name);
    EXPECT_EQ(b.section, "paper") << name;
    EXPECT_EQ(b.order, order) << name;
  }
}

TEST(FigureSpec, StructuralErrors) {
  std::string e = error_of("[figure\nname = 1");
  EXPECT_EQ(e.substr(0, 11), "fig.toml:1:") << e;
  EXPECT_NE(error_of("[[run]]\nid = \"a\"\nscenario = \"door\"\n").find("a [figure] table is required"),
            std::string::npos);
  EXPECT_NE(error_of("[figure]\nname = \"x\"\n").find("field 'run': at least one [[run]] or [[sweep]] is required"),
            std::string::npos);
  EXPECT_NE(
      error_of("[figure]\nname = \"x\"\n[[run]]\nid = \"a\"\nscenario = \"door\"\n").find("at least one [[panel]]"),
      std::string::npos);
  EXPECT_NE(error_of("[figure]\nname = \"x\"\n[[run]]\nid = \"a\"\n").find("field 'run[1].scenario': is required"),
            std::string::npos);
  EXPECT_NE(error_of("[figure]\nname = \"x\"\n[extra]\n").find("field 'extra': unknown key"), std::string::npos);
}

TEST(FigureSpec, EveryBuiltinParses) {
  ASSERT_GE(builtin_figures().size(), 5u);
  for (const BuiltinFigure& b : builtin_figures()) {
    FigureSpec f;
    ASSERT_NO_THROW(f = parse_figure_spec(b.toml, b.name)) << b.name;
    EXPECT_EQ(f.name, b.name) << "figure.name must match the file name";
    EXPECT_FALSE(f.caption.empty()) << b.name;
    EXPECT_EQ(load_figure_spec(b.name).runs.size(), f.runs.size());
  }
  for (const char* name : {"fig2", "fig3", "fig4", "fig5", "fig8"}) EXPECT_NO_THROW(load_figure_spec(name)) << name;
  try {
    load_figure_spec("fig99");
    ADD_FAILURE();
  } catch (const Error& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.rfind("unknown figure 'fig99' (built-in figures: ", 0), 0u) << w;
    EXPECT_NE(w.find(" fig2, "), std::string::npos) << w;
    EXPECT_NE(w.find("; or give a path to a .toml file)"), std::string::npos) << w;
  }
  EXPECT_THROW(load_figure_spec("/nonexistent/fig.toml"), Error);
}

}  // namespace
}  // namespace gs::reports

namespace gs::reports {
namespace {

const char* kSweep = R"toml(
[figure]
name = "s"
[[sweep]]
id = "c"
scenario = "door"
parameter = "controller.torque.C"
values = [0.5, 1]
overrides = ["run.duration_s=7"]
[[panel]]
  [[panel.series]]
  sweep = "c"
  y = "tilt_deg"
  stat = "slope"
  from_s = 1.5
  to_s = 7
)toml";

TEST(FigureSpec, SweepsExpandIntoRuns) {
  FigureSpec f = parse_figure_spec(kSweep, "s.toml");
  ASSERT_EQ(f.sweeps.size(), 1u);
  EXPECT_EQ(f.sweeps[0].run_ids, (std::vector<std::string>{"c[0]", "c[1]"}));
  ASSERT_EQ(f.runs.size(), 2u);
  EXPECT_EQ(f.runs[1].id, "c[1]");
  EXPECT_EQ(f.runs[1].overrides, (std::vector<std::string>{"run.duration_s=7", "controller.torque.C=1"}));
  EXPECT_EQ(f.runs[0].overrides.back(), "controller.torque.C=0.5");
  const SeriesSpec& s = f.panels[0].series[0];
  EXPECT_EQ(s.sweep, "c");
  EXPECT_TRUE(s.run.empty());
  EXPECT_EQ(s.stat, SweepStat::slope);
  EXPECT_EQ(s.from_s, 1.5);
  EXPECT_EQ(s.to_s, 7);
}

TEST(FigureSpec, SweepErrors) {
  auto err = [](const std::string& text) {
    try {
      parse_figure_spec(text, "s.toml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  auto rep = [](std::string s, const std::string& a, const std::string& b) {
    return s.replace(s.find(a), a.size(), b);
  };
  EXPECT_EQ(err(rep(kSweep, "stat = \"slope\"", "stat = \"median\"")),
            "s.toml:14: field 'panel[1].series[1].stat': 'median' is not one of final, mean, max, min, slope, time_to");
  EXPECT_EQ(err(rep(kSweep, "sweep = \"c\"", "sweep = \"d\"")),
            "s.toml:12: field 'panel[1].series[1].sweep': no [[sweep]] has id 'd'");
  EXPECT_EQ(err(rep(kSweep, "values = [0.5, 1]", "values = []")),
            "s.toml:8: field 'sweep[1].values': must be a non-empty array of numbers");
  EXPECT_EQ(err(rep(kSweep, "values = [0.5, 1]", "values = [0.5, \"x\"]")),
            "s.toml:8: field 'sweep[1].values': must be finite numbers");
  EXPECT_EQ(err(rep(kSweep, "to_s = 7", "to_s = 1")),
            "s.toml:16: field 'panel[1].series[1].to_s': must be greater than from_s");
  EXPECT_EQ(err(rep(kSweep, "stat = \"slope\"", "stat = \"time_to\"")),
            "s.toml:11: field 'panel[1].series[1].threshold': stat = \"time_to\" needs a threshold");
  EXPECT_EQ(err(rep(kSweep, "  y = \"tilt_deg\"", "  x = \"t_s\"\n  y = \"tilt_deg\"")),
            "s.toml:13: field 'panel[1].series[1].x': a sweep series plots against its parameter; x is not used");
  EXPECT_EQ(err(rep(kSweep, "  sweep = \"c\"", "  run = \"c[0]\"\n  sweep = \"c\"")),
            "s.toml:13: field 'panel[1].series[1].sweep': give run or sweep, not both");
}

}  // namespace
}  // namespace gs::reports
