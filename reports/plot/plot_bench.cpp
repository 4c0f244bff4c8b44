// SPDX-License-Identifier: MIT
// Rendering cost of a Fig.-2-sized plot: 4 runs × 1800 samples (30 s at 60 Hz), a band and
// regather spans, to PNG (at the default 2 px/pt), SVG and PDF.
#include <benchmark/benchmark.h>

#include <cmath>

#include "reports/plot/plot.h"

namespace {

gs::plot::Figure fig2_like() {
  using namespace gs::plot;
  Figure f;
  f.title = "Door angle";
  Panel& p = f.add_panel();
  p.x.label = "Time (s)";
  p.y.label = "θ (Degree)";
  p.x.min = 0;
  p.x.max = 30;
  const Color c[] = {colors::red, colors::blue, colors::green, colors::cyan};
  for (int run = 0; run < 4; ++run) {
    std::vector<double> t, y, lo, hi;
    for (int i = 0; i < 1800; ++i) {
      t.push_back(i / 60.0);
      y.push_back(70 * (1 - std::exp(-i * (0.0005 + 0.0003 * run))));
      lo.push_back(y.back() - 2);
      hi.push_back(y.back() + 2);
    }
    if (run == 0) p.add_band("sd", t, lo, hi, {1, 0, 0, 0.2});
    p.add_line("run " + std::to_string(run), t, y, {c[run], 1.5, Dash::solid});
  }
  p.add_span(16.5, 27.6, "regather");
  return f;
}

void BM_PlotRender(benchmark::State& state) {
  const auto format = static_cast<gs::plot::Format>(state.range(0));
  const gs::plot::Figure f = fig2_like();
  for (auto _ : state) benchmark::DoNotOptimize(gs::plot::render_bytes(f, format));
}
BENCHMARK(BM_PlotRender)->Arg(0)->Arg(1)->Arg(2)->ArgNames({"png0_svg1_pdf2"})->Unit(benchmark::kMillisecond);

}  // namespace
