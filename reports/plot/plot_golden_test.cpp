// SPDX-License-Identifier: MIT
// Golden image of a plot with every feature of gs::plot (stacked panels sharing x, title,
// UTF-8 labels, grid, shaded spans, a band, dashed and dash-dot lines, markers, a scatter,
// reference lines, legends in two corners), compared by decoded pixels against
// tests/golden/plot-features/features.png, entry "plot-features/features" of the one manifest
// tests/golden/manifest.toml. Accept a deliberate change with `make golden-update`
// (GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden), then review the PNG and manifest and commit them.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>

#include "render/image/golden.h"
#include "reports/plot/plot.h"

namespace gs::plot {
namespace {

Figure features() {
  Figure f;
  f.title = "Every feature: θ, °, σ², ±";
  f.style.width_pt = 400;
  f.style.height_pt = 420;
  Panel& a = f.add_panel();
  a.y.label = "θ (°)";
  a.grid = true;
  a.legend = LegendPosition::upper_left;
  std::vector<double> t, y1, y2, lo, hi;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(i * 0.1);
    y1.push_back(80 * (1 - std::exp(-i * 0.01)));
    y2.push_back(20 * std::sin(i * 0.05));
    lo.push_back(y1.back() - 6);
    hi.push_back(y1.back() + 6);
  }
  a.add_span(12, 16, "regather");
  a.add_band("", t, lo, hi, {0, 0.6, 0, 0.25});
  a.add_hline(30, "Goal");
  a.add_line("C = 5L/8", t, y1, {colors::green, 1.5, Dash::solid});
  a.add_line("C = L", t, y2, {colors::red, 1.2, Dash::dash_dot});
  Panel& b = f.add_panel();
  b.x.label = "Time (s)";
  b.y.label = "σ² (m²)";
  b.x.min = 0;
  b.x.max = 20;
  b.legend = LegendPosition::lower_right;
  LineSeries& m = b.add_line("markers", {2, 6, 10, 14, 18}, {1, 4, 2, 5, 3}, {colors::blue, 1, Dash::dashed});
  m.markers = true;
  m.marker = Marker::square;
  b.add_scatter("scatter", {4, 8, 12, 16}, {0.5, 1.5, 0.8, 2.2}, colors::magenta, Marker::triangle);
  b.add_vline(10, "t = 10 s", {colors::gray, 1, Dash::dotted});
  return f;
}

TEST(PlotGolden, EveryFeature) {
  gs::render::GoldenOptions o;
  o.suite = "plot-features";
  o.command = "reports/plot/plot_golden_test.cpp features(): every gs::plot feature, render_image at scale 1.5";
  o.renderer = std::string("cairo ") + cairo_version_string() + " / FreeType, DejaVu Sans";
  gs::render::GoldenResult r = gs::render::check_golden("features", render_image(features(), 1.5), o);
  EXPECT_TRUE(r.passed) << r.message;
}

}  // namespace
}  // namespace gs::plot
