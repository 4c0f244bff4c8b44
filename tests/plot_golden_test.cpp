// SPDX-License-Identifier: MIT
// Plot goldens (label golden, CPU): the plots of Figs. 2, 3, 4, 5 and 8 from their figure
// definitions (reports/figures/figN.toml) in --quick form (runs cut to the definition's
// quick_duration_s, at most quick_seeds seeds; the definitions fix the seeds), built with the reports
// library as `globalswarm figure figN --quick` builds them, rasterised at the definition's size and
// compared by decoded pixels with tests/golden/plots/figN.png. (reports/plot/plot_golden_test.cpp
// covers the plotting features themselves with a synthetic figure.)
#include <cairo.h>
#include <gtest/gtest.h>
#include <fmt/format.h>

#include "render/image/golden.h"
#include "reports/figure_build.h"
#include "reports/figure_def.h"
#include "reports/figure_run.h"
#include "reports/plot/render.h"

namespace gs::tests {
namespace {

class PlotGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(PlotGolden, QuickFigure) {
  const std::string name = GetParam();
  const reports::FigureSpec spec = reports::load_figure_spec(name);
  reports::FigureRunOptions options;
  options.quick = true;
  options.jobs = 1;  // ctest runs tests in parallel already
  options.quiet = true;
  const auto tables = reports::run_figure_jobs(reports::figure_jobs(spec, true), options);
  const plot::Figure figure = reports::build_figure(spec, tables);
  const render::Image image = plot::render_image(figure, 1.0);
  render::GoldenOptions o;
  o.suite = "plots";
  o.command = fmt::format("globalswarm figure {} --quick (reports/figures/{}.toml), raster at scale 1", name, name);
  o.renderer = std::string("cairo ") + cairo_version_string() + " / FreeType, DejaVu Sans";
  const auto r = render::check_golden(name, image, o);
  EXPECT_TRUE(r.passed) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Figures, PlotGolden, ::testing::Values("fig2", "fig3", "fig4", "fig5", "fig8"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace gs::tests
