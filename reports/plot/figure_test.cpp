// SPDX-License-Identifier: MIT
#include "reports/plot/figure.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace gs::plot {
namespace {

Figure simple() {
  Figure f;
  f.title = "door";
  Panel& p = f.add_panel();
  p.y.label = "θ (Degree)";
  p.add_line("C = L", {0, 1, 2}, {0, 1, 4});
  return f;
}

std::string error_of(const Figure& f) {
  try {
    validate(f);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Validate, AcceptsAGoodFigure) { EXPECT_NO_THROW(validate(simple())); }

TEST(Validate, NaNNamesSeriesAndIndex) {
  Figure f = simple();
  f.panels[0].lines[0].y[1] = std::nan("");
  EXPECT_EQ(error_of(f), "plot 'door', panel 1 ('θ (Degree)'), line 'C = L': y[1] is NaN");
  f.panels[0].lines[0].y[1] = INFINITY;
  EXPECT_NE(error_of(f).find("y[1] is infinite"), std::string::npos);
}

TEST(Validate, EmptyAndMismatchedSeries) {
  Figure f = simple();
  f.panels[0].lines[0].x.clear();
  f.panels[0].lines[0].y.clear();
  EXPECT_NE(error_of(f).find("line 'C = L': series is empty"), std::string::npos) << error_of(f);
  f = simple();
  f.panels[0].lines[0].y.pop_back();
  EXPECT_NE(error_of(f).find("x has 3 values but y has 2"), std::string::npos) << error_of(f);
}

TEST(Validate, InvertedFixedLimits) {
  Figure f = simple();
  f.panels[0].x.min = 30;
  f.panels[0].x.max = 0;
  EXPECT_NE(error_of(f).find("x-axis fixed limits [30, 0] are inverted or empty"), std::string::npos) << error_of(f);
  f.panels[0].x.max = 30;
  EXPECT_NE(error_of(f).find("inverted or empty"), std::string::npos);
  f.panels[0].x.max = 31;
  EXPECT_NO_THROW(validate(f));
}

TEST(Validate, SharedAxisLimitsMustAgree) {
  Figure f = simple();
  f.panels.push_back(f.panels[0]);
  f.panels[0].x.max = 200;
  f.panels[1].x.max = 255;
  EXPECT_NE(error_of(f).find("fix different x maxima"), std::string::npos) << error_of(f);
  f.share_x = false;
  EXPECT_NO_THROW(validate(f));
}

TEST(Validate, BandsSpansAndOthers) {
  Figure f = simple();
  f.panels[0].add_band("mean ± sd", {0, 1}, {0, 2}, {1, 1});
  EXPECT_NE(error_of(f).find("band 'mean ± sd': lower[1] = 2 is above upper[1] = 1"), std::string::npos) << error_of(f);
  f = simple();
  f.panels[0].add_span(5, 3, "regather");
  EXPECT_NE(error_of(f).find("span 'regather': x0 = 5 must be less than x1 = 3"), std::string::npos);
  f = simple();
  f.panels[0].lines[0].stroke.width_pt = 0;
  EXPECT_NE(error_of(f).find("stroke width_pt must be positive"), std::string::npos);
  f = simple();
  f.panels[0].lines[0].stroke.color.g = 1.5;
  EXPECT_NE(error_of(f).find("outside [0, 1]"), std::string::npos);
  f = simple();
  f.panels[0].y.label = "bad \xff label";
  EXPECT_NE(error_of(f).find("y is not valid UTF-8"), std::string::npos) << error_of(f);
  Figure empty;
  EXPECT_NE(error_of(empty).find("figure has no panels"), std::string::npos);
  empty.add_panel();
  EXPECT_NE(error_of(empty).find("panel has no data and no fixed limits"), std::string::npos);
}

TEST(ParseColor, NamesHexAndComponents) {
  Color c = parse_color("red");
  EXPECT_EQ(c.r, 1);
  EXPECT_EQ(c.g, 0);
  c = parse_color("#00728a");
  EXPECT_DOUBLE_EQ(c.g, 0x72 / 255.0);
  EXPECT_DOUBLE_EQ(c.b, 0x8a / 255.0);
  EXPECT_EQ(c.a, 1);
  c = parse_color("#ff000080");
  EXPECT_DOUBLE_EQ(c.a, 128 / 255.0);
  c = parse_color(" 0, 0.447, 0.741 ");
  EXPECT_DOUBLE_EQ(c.g, 0.447);
  c = parse_color("1,0,0,0.2");
  EXPECT_DOUBLE_EQ(c.a, 0.2);
  for (const char* bad : {"", "reddish", "#12345", "#gg0000", "1,2,3", "0.5,0.5", "0,0,0,0,0"})
    EXPECT_THROW(parse_color(bad), Error) << bad;
  try {
    parse_color("purplish");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'purplish'"), std::string::npos);
  }
}

TEST(ParseEnums, KnownAndUnknown) {
  EXPECT_EQ(parse_dash("dashed"), Dash::dashed);
  EXPECT_EQ(parse_dash("dash-dot"), Dash::dash_dot);
  EXPECT_EQ(parse_marker("square"), Marker::square);
  EXPECT_EQ(parse_legend_position("lower-left"), LegendPosition::lower_left);
  EXPECT_THROW(parse_dash("wavy"), Error);
  EXPECT_THROW(parse_marker("star"), Error);
  EXPECT_THROW(parse_legend_position("middle"), Error);
}

}  // namespace
}  // namespace gs::plot
