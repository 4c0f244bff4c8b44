// SPDX-License-Identifier: MIT
// The sweep plots: one line and mean ± sd band per group of the other parameters, the marginal
// mean when there are too many groups, nothing for string parameters or single values.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sweep/results.h"
#include "core/sweep/sweep_def.h"
#include "reports/sweep_plots.h"

namespace gs::reports {
namespace {

sweep::SweepDef def_of(const std::string& params) {
  return sweep::parse_sweep(
      "[sweep]\nscenario = 'door'\nseeds = 2\n" + params + "[outputs]\nsummary = ['outcome.rotation_deg']\n", "p.toml");
}

// Runs with value = 10 * (first parameter) + (second parameter index) + (seed slot) / 2.
sweep::SweepResults results_of(const sweep::SweepDef& d, std::size_t fail_index = 9999) {
  std::vector<sweep::RunRow> rows;
  for (std::size_t i = 0; i < d.runs(); ++i) {
    sweep::RunSpec s = sweep::run_spec(d, i);
    sweep::RunRow r;
    r.index = i;
    r.point = s.point;
    r.ok = i != fail_index;
    double second = s.values.size() > 1 ? double(s.point % d.parameters[1].values.size()) : 0.0;
    r.values = {r.ok ? 10 * *s.values[0].number() + second + double(i % 2) / 2 : NAN};
    rows.push_back(r);
  }
  return sweep::aggregate(d, std::move(rows), "");
}

TEST(SweepPlots, OneLineAndBandPerGroupOfTheOtherParameter) {
  auto d = def_of(
      "[[parameter]]\nkey = 'controller.torque.C'\nvalues = [0.5, 0.75, 1.0]\n"
      "[[parameter]]\nkey = 'robots.count'\nvalues = [60, 144]\n");
  auto r = results_of(d, 0);  // run 0 (C 0.5, count 60, slot 0) failed
  plot::Figure f = sweep_figure(r, 0, 0);
  ASSERT_EQ(f.panels.size(), 1u);
  const auto& p = f.panels[0];
  EXPECT_EQ(p.x.label, "controller.torque.C");
  EXPECT_EQ(p.y.label, "outcome.rotation_deg");
  ASSERT_EQ(p.lines.size(), 2u);
  EXPECT_EQ(p.lines[0].label, "robots.count = 60");
  EXPECT_EQ(p.lines[1].label, "robots.count = 144");
  EXPECT_EQ(p.lines[1].x, (std::vector<double>{0.5, 0.75, 1.0}));
  // count 144 (index 1): 10 C + 1 + {0, 0.5}: mean 10 C + 1.25, sd sqrt(0.125).
  EXPECT_DOUBLE_EQ(p.lines[1].y[2], 11.25);
  EXPECT_NEAR(p.bands[1].upper[2] - p.bands[1].lower[2], 2 * std::sqrt(0.125), 1e-12);
  // The failed run is left out: C 0.5, count 60 has one value and no spread.
  EXPECT_DOUBLE_EQ(p.lines[0].y[0], 5.5);
  EXPECT_DOUBLE_EQ(p.bands[0].lower[0], p.bands[0].upper[0]);
  // Against robots.count: three groups (one per C).
  EXPECT_EQ(sweep_figure(r, 0, 1).panels[0].lines.size(), 3u);
}

TEST(SweepPlots, ManyGroupsGiveTheMarginalMean) {
  auto d = def_of(
      "[[parameter]]\nkey = 'controller.torque.C'\nvalues = [0.5, 1.0]\n"
      "[[parameter]]\nkey = 'robots.count'\nstart = 10\nstop = 80\nstep = 10\n");
  auto r = results_of(d);
  plot::Figure f = sweep_figure(r, 0, 0);  // 8 values of robots.count > kMaxSweepGroups
  ASSERT_EQ(f.panels.size(), 1u);
  ASSERT_EQ(f.panels[0].lines.size(), 1u);
  // Over all 16 runs at C = 1.0: 10 + mean(0..7) + 0.25 = 13.75.
  EXPECT_DOUBLE_EQ(f.panels[0].lines[0].y[1], 13.75);
}

TEST(SweepPlots, NothingToDrawForStringsAndSingleValues) {
  auto d = def_of(
      "[[parameter]]\nkey = 'controller.torque.C'\nvalues = [0.5]\n"
      "[[parameter]]\nkey = 'controller.torque.law'\nvalues = ['paper', 'original']\n");
  auto r = results_of(d);
  EXPECT_TRUE(sweep_figure(r, 0, 0).panels.empty());
  EXPECT_TRUE(sweep_figure(r, 0, 1).panels.empty());
  EXPECT_TRUE(write_sweep_plots(r).empty());
}

}  // namespace
}  // namespace gs::reports
