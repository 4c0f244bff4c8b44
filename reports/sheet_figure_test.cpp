// SPDX-License-Identifier: MIT
// Contact-sheet definitions without GL: the built-in sheets parse as sheets, and sheet_times()
// turns times_s, fractions, target-angle switches and mode switches into the right columns for
// made-up runs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "reports/figure_def.h"
#include "reports/sheet_figure.h"

namespace gs::reports {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// A run saved every 0.5 s up to end_s (frames and rows), whose target angle is 10° and
/// adds 90° at each of `switches_s` (and 2° at 30 s: too small to be a switch).
render::RunData made_up_run(double end_s, const std::vector<double>& switches_s) {
  render::RunData d;
  d.dir = "made-up";
  for (long k = 0; k * 0.5 <= end_s + 1e-9; ++k) {
    render::FrameRecord r;
    r.step = k * 30;
    r.t_s = static_cast<double>(k) * 0.5;
    double target_deg = 10;
    for (double s : switches_s)
      if (r.t_s >= s) target_deg += 90;
    if (r.t_s >= 30) target_deg += 2;
    if (k % 7 != 3) r.target_theta_rad = target_deg * kDeg;  // some rows have no target
    d.rows.push_back(r);
    render::RobotSnapshot s;
    s.step = r.step;
    s.t_s = r.t_s;
    s.row = d.rows.size() - 1;
    d.snapshots.push_back(s);
  }
  return d;
}

SheetSpec sheet_with_rows(std::size_t n) {
  SheetSpec s;
  s.rows.resize(n);
  return s;
}

TEST(SheetTimes, FractionsOfTheShortestRunRounded) {
  const render::RunData a = made_up_run(120, {}), b = made_up_run(40, {});
  SheetSpec s = sheet_with_rows(2);
  s.fractions = {0, 1.0 / 3, 2.0 / 3, 1};
  s.round_s = 1;
  EXPECT_EQ(sheet_times(s, {&a, &b}), (std::vector<double>{0, 13, 27, 40}));
  s.round_s = 0;
  const auto exact = sheet_times(s, {&a, &b});
  ASSERT_EQ(exact.size(), 4u);
  EXPECT_DOUBLE_EQ(exact[1], 40.0 / 3);
  s.round_s = 5;
  EXPECT_EQ(sheet_times(s, {&b, &a}), (std::vector<double>{0, 15, 25, 40}));
}

TEST(SheetTimes, ExplicitTimesJoinSortedAndOnce) {
  const render::RunData a = made_up_run(40, {});
  SheetSpec s = sheet_with_rows(1);
  s.times_s = {25, 3.5, 40};
  s.fractions = {1, 0};
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 3.5, 25, 40}));
}

TEST(SheetTimes, TargetSwitchesWithTheirGap) {
  // Switches at 2 s (within the gap of 0.05 x 100 s after t = 0), 18.5 s, 20 s (within the gap
  // after 18.5 s) and 60 s; the 2° change at 30 s is no switch.
  const render::RunData a = made_up_run(100, {2, 18.5, 20, 60, 80});
  SheetSpec s = sheet_with_rows(1);
  s.fractions = {0, 0.75, 1};
  s.round_s = 1;
  s.target_switches = 2;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 18.5, 60, 75, 100}));
  s.switch_min_gap = 0;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 2, 18.5, 75, 100}));
  s.target_switches = 4;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 2, 18.5, 20, 60, 75, 100}));
}

TEST(SheetTimes, MissingSwitchesAreEvenlySpaced) {
  // One switch in a 40 s run, two asked for: the second is shown at 2/3 of the run.
  const render::RunData one = made_up_run(40, {18.5}), none = made_up_run(40, {});
  SheetSpec s = sheet_with_rows(1);
  s.fractions = {0, 0.75, 1};
  s.round_s = 1;
  s.target_switches = 2;
  EXPECT_EQ(sheet_times(s, {&one}), (std::vector<double>{0, 18.5, 27, 30, 40}));
  EXPECT_EQ(sheet_times(s, {&none}), (std::vector<double>{0, 13, 27, 30, 40}));
}

TEST(SheetTimes, SwitchesComeFromTheFirstRow) {
  const render::RunData with = made_up_run(100, {50}), without = made_up_run(100, {});
  SheetSpec s = sheet_with_rows(2);
  s.target_switches = 1;
  EXPECT_EQ(sheet_times(s, {&with, &without}), (std::vector<double>{50}));
  EXPECT_EQ(sheet_times(s, {&without, &with}), (std::vector<double>{50}));  // missing: 1/2 of 100 s
  s.round_s = 1;
  const render::RunData odd = made_up_run(99, {});
  EXPECT_EQ(sheet_times(s, {&odd, &with}), (std::vector<double>{50}));  // 49.5 rounded
}

/// A run saved every 0.5 s up to end_s (frames and rows) through the given modes: each
/// (start_s, mode) holds until the next one's start.
render::RunData moded_run(double end_s, const std::vector<std::pair<double, std::string>>& modes) {
  render::RunData d = made_up_run(end_s, {});
  for (render::FrameRecord& r : d.rows)
    for (const auto& [from_s, mode] : modes)
      if (r.t_s >= from_s) r.mode = mode;
  return d;
}

TEST(SheetTimes, ModeSwitchesKeepTheStartTheGoalAndNewModesFirst) {
  // orient, regather at 4 s, orient at 6 s, approach at 10 s, regather at 20 s, approach at
  // 22 s, follow at 40 s, regather at 60 s, follow at 62 s, done at 90 s, to the end at 300 s.
  const render::RunData a = moded_run(300, {{0, "orient"},
                                            {4, "regather"},
                                            {6, "orient"},
                                            {10, "approach"},
                                            {20, "regather"},
                                            {22, "approach"},
                                            {40, "follow"},
                                            {60, "regather"},
                                            {62, "follow"},
                                            {90, "done"}});
  SheetSpec s = sheet_with_rows(1);
  s.mode_switches = true;
  s.max_frames = 5;
  s.switch_min_gap = 0.08;  // 7.2 s of the 90 s to the goal: regather at 4 s is too near t = 0
  // First entries: approach (10 s) and follow (40 s); then the switch farthest from 0, 10, 40 and
  // 90 s: 62 s (22 s from both 40 and 90; 60 s is 20 s from 40).
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 10, 40, 62, 90}));
  // Two frames: the start and the goal; without a gap the regather at 4 s is the first new mode.
  s.max_frames = 2;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 90}));
  s.max_frames = 3;
  s.switch_min_gap = 0;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 4, 90}));
  // More frames than switches at the gap: only those that keep it. After 0, 10, 40, 62 and 90 s
  // the farthest is 22 s (12 s from 10 s; 20 s is only 10 s from it); then 20 s is 2 s from
  // 22 s, and 4, 6 and 60 s are too near 0, 10 and 62 s.
  s.max_frames = 64;
  s.switch_min_gap = 0.08;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 10, 22, 40, 62, 90}));
  // The mode at t = 0 is no new mode when it comes again (orient at 6 s).
  s.switch_min_gap = 0;
  s.max_frames = 4;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 4, 10, 90}));
}

/// Keeps the robots' frames of a run every `every_s` seconds only (rows stay every 0.5 s).
void thin_frames(render::RunData& d, double every_s) {
  std::vector<render::RobotSnapshot> kept;
  for (const render::RobotSnapshot& s : d.snapshots)
    if (std::fmod(s.t_s, every_s) == 0) kept.push_back(s);
  d.snapshots = kept;
}

TEST(SheetTimes, ModeSwitchesWithoutAGoalEndAtTheRunsEndOnSavedFrames) {
  // No "done": the last frame is the run's end. The rows switch at 10.5 s and 30.5 s, between
  // the frames saved every 2 s: each tile is at its nearest saved frame (10 s, 30 s).
  render::RunData a = moded_run(40, {{0, "orient"}, {10.2, "approach"}, {30.4, "follow"}});
  thin_frames(a, 2);
  SheetSpec s = sheet_with_rows(1);
  s.mode_switches = true;
  s.max_frames = 5;
  EXPECT_EQ(sheet_times(s, {&a}), (std::vector<double>{0, 10, 30, 40}));
  // A second, shorter row sets the length: switches after its end are not shown.
  render::RunData b = moded_run(20, {{0, "orient"}});
  thin_frames(b, 2);
  SheetSpec two = sheet_with_rows(2);
  two.mode_switches = true;
  EXPECT_EQ(sheet_times(two, {&a, &b}), (std::vector<double>{0, 10, 20}));
}

TEST(SheetTimes, RefusesRunsWithoutFramesOrTheWrongCount) {
  render::RunData empty;
  empty.dir = "runs/empty";
  const render::RunData a = made_up_run(10, {});
  SheetSpec s = sheet_with_rows(1);
  s.times_s = {0};
  try {
    sheet_times(s, {&empty});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "runs/empty: the run has no saved frame (robots.csv)");
  }
  EXPECT_THROW(sheet_times(s, {&a, &a}), Error);
  EXPECT_THROW(sheet_times(s, {}), Error);
}

TEST(SheetSpecs, BuiltinSheetsAreFigures6_7And9) {
  std::vector<std::string> sheets;
  for (const BuiltinFigure& b : builtin_figures())
    if (load_figure_spec(b.name).kind == FigureKind::sheet) sheets.push_back(b.name);
  EXPECT_EQ(sheets, (std::vector<std::string>{"fig6", "fig7", "fig9"}));

  const FigureSpec f6 = load_figure_spec("fig6");
  EXPECT_EQ(f6.section, "paper");
  EXPECT_EQ(f6.order, 6);
  EXPECT_EQ(f6.title, "Fig. 6: line following (contact sheet)");
  ASSERT_EQ(f6.runs.size(), 1u);
  EXPECT_EQ(f6.runs[0].scenario, "line");
  EXPECT_EQ(f6.sheet.fractions, (std::vector<double>{0, 0.3, 0.6, 1}));
  EXPECT_EQ(f6.sheet.tile_width_px, 640);
  EXPECT_EQ(f6.sheet.tile_height_px, 360);
  EXPECT_TRUE(f6.panels.empty());

  const FigureSpec f7 = load_figure_spec("fig7");
  ASSERT_EQ(f7.sheet.rows.size(), 2u);
  EXPECT_EQ(f7.sheet.rows[0].label, "naive");
  EXPECT_EQ(f7.find_run(f7.sheet.rows[0].run)->scenario, "pose-naive");
  EXPECT_EQ(f7.sheet.rows[1].label, "perpendicular");
  EXPECT_EQ(f7.find_run(f7.sheet.rows[1].run)->scenario, "pose");
  EXPECT_EQ(f7.sheet.fractions[1], 1.0 / 3);  // the TOML's 0.3333333333333333 is the double 1/3
  EXPECT_EQ(f7.sheet.fractions[2], 2.0 / 3);

  const FigureSpec f9 = load_figure_spec("fig9");
  EXPECT_TRUE(f9.sheet.mode_switches);
  EXPECT_EQ(f9.sheet.max_frames, 5);
  EXPECT_EQ(f9.sheet.target_switches, 0);
  EXPECT_TRUE(f9.sheet.fractions.empty());
  EXPECT_EQ(f9.find_run("pose")->overrides, (std::vector<std::string>{"run.duration_s=300"}));
}

TEST(SheetSpecs, PlotsAndSheetsDoNotMix) {
  const FigureSpec f6 = load_figure_spec("fig6");
  try {
    build_figure(f6, {});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("builtin:fig6: figure 'fig6' is a contact sheet"), std::string::npos)
        << e.what();
  }
  try {
    render_sheet_figure(load_figure_spec("fig2"), "/nonexistent-dir-never-created", {});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "builtin:fig2: figure 'fig2' is not a contact sheet");
  }
}

}  // namespace
}  // namespace gs::reports
