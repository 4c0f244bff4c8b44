// SPDX-License-Identifier: MIT
// The predictive check (check_prediction, `globalswarm fit-check`): on a recording of the same
// model its errors are small; with a calibration of another speed they grow with the horizon; a
// light log that runs past the tracker's last frame is an error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/recording.h"
#include "core/run.h"
#include "core/scenario.h"
#include "fit/fit.h"

namespace gs::fit {
namespace {

// 8 robots on a grid under a program of the eight lights, 5 s each, 2 mm tracking noise.
Recording program_recording(const std::string& name, double duration_s) {
  Scenario s = load_scenario("kilobot");
  s.robots.count = 8;
  s.robots.layout = Layout::grid;
  s.robots.grid_x0_m = 0.3;
  s.robots.grid_y0_m = 0.35;
  s.robots.grid_columns = 4;
  s.robots.grid_pitch_m = 0.3;
  s.kilobot.heading_noise_rad = 0.1;
  s.kilobot.program_masks = {1, 4, 16, 64, 2, 32, 8, 128};
  s.kilobot.program_period_s = 5.0;
  s.run.duration_s = duration_s;
  RecordOptions ro;
  ro.dir = (std::filesystem::temp_directory_path() / ("gs_check_" + name)).string();
  ro.noise_m = 0.002;
  ro.seed = 3;
  std::unique_ptr<RunObserver> rec = make_recorder(s, ro);
  RunOptions o;
  o.quiet = true;
  o.observers.push_back(rec.get());
  run_scenario(s, o);
  return read_recording(ro.dir);
}

Calibration calibration(double speed, double tau) {
  Calibration c;
  c.speed_mps.value = speed;
  c.response_time_s.value = tau;
  return c;
}

double max_within(const PredictionCheck& c, double h) {
  double m = 0;
  for (std::size_t k = 0; k < c.t_s.size() && c.t_s[k] <= h; ++k) m = std::max(m, c.mean_error_m[k]);
  return m;
}

TEST(FitCheck, SameModelPredictsTheSwarmMeanWithinMillimetres) {
  const Recording rec = program_recording("same", 40);
  const PredictionCheck c = check_prediction(rec, load_scenario("kilobot"), calibration(0.01, 0.5));
  ASSERT_GT(c.t_s.size(), 390u);
  std::printf("same model: mean error max %.4f m within 10 s, %.4f m within 40 s; spread error at 40 s %+.4f m\n",
              max_within(c, 10), max_within(c, 40), c.spread_error_m.back());
  // The start positions carry the 2 mm tracking noise and the heading noise (0.1 rad) is not
  // replayed: the mean of 8 robots is off by 3.7 mm at most (measured), in 10 s as in 40 s.
  EXPECT_LT(max_within(c, 10), 0.005);
  EXPECT_LT(max_within(c, 40), 0.005);
  EXPECT_LT(std::abs(c.spread_error_m.back()), 0.01);
  ASSERT_EQ(c.horizons_s.size(), 2u);  // 10 and 30 s
  EXPECT_EQ(c.horizons_s[1], 30.0);
}

TEST(FitCheck, AnotherSpeedMakesTheErrorGrowWithTheHorizon) {
  const Recording rec = program_recording("other", 40);
  const PredictionCheck c = check_prediction(rec, load_scenario("kilobot"), calibration(0.012, 0.5));
  std::printf("speed +20 %%: mean error max %.4f m within 10 s, %.4f m within 40 s\n", max_within(c, 10),
              max_within(c, 40));
  // 0.002 m/s too fast: the mean runs ahead along each 5 s leg (measured: 12 mm within 10 s, 15 mm
  // within 40 s, against 3.7 mm for the right speed).
  EXPECT_GT(max_within(c, 10), 0.01);
  EXPECT_GT(max_within(c, 40), 0.012);
  EXPECT_GT(max_within(c, 40), 2 * max_within(c, 1));
}

// fit with a held-out part: the fit sees only the first 45 s (its span says so), and the check
// replays the last 30 s in two windows of 15 s, each within a centimetre; a held-out part that
// leaves nothing to fit is an error.
TEST(FitCheck, HeldOutWindowsAreLeftOutOfTheFitAndPredicted) {
  const Recording rec = program_recording("holdout", 75);
  FitOptions opt;
  opt.holdout_s = 30;
  opt.holdout_window_s = 15;
  opt.fit_object = false;
  const FitResult r = fit_recording(rec, load_scenario("kilobot"), opt);
  const double span = rec.robots.back().t_s - rec.robots.front().t_s;
  EXPECT_NEAR(r.calibration.time_span_s, span - 30, 1e-6);
  ASSERT_TRUE(r.calibration.speed_mps.value && r.calibration.response_time_s.value);
  EXPECT_NEAR(*r.calibration.speed_mps.value, 0.01, 0.03 * 0.01);
  std::printf("fitted on 45 s: speed %.6f tau %.4f\n", *r.calibration.speed_mps.value,
              *r.calibration.response_time_s.value);
  ASSERT_EQ(r.holdout.size(), 2u);
  EXPECT_NEAR(r.holdout_t0_s[0], rec.robots.back().t_s - 30, 1e-6);
  EXPECT_NEAR(r.holdout_t0_s[1], rec.robots.back().t_s - 15, 1e-6);
  for (const auto& c : r.holdout) {
    std::printf("held out: %s\n", check_summary(c).c_str());
    EXPECT_NEAR(c.t_s.back(), 15.0, 0.11);
    EXPECT_EQ(c.replay.ids.size(), 8u);
    // Measured 7.4 and 7.0 mm: later in the program the legs take robots near the walls.
    EXPECT_LT(max_within(c, 15), 0.01);
  }
  EXPECT_TRUE(r.holdout_notes.empty());
  opt.holdout_s = span - 0.5;
  try {
    fit_recording(rec, load_scenario("kilobot"), opt);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--holdout 74.5 s leaves less than 1 s"), std::string::npos) << e.what();
  }
}

TEST(FitCheck, ALightLogPastTheTrackersLastFrameIsAnError) {
  Recording rec = program_recording("late", 12);
  rec.lights.push_back({rec.robots.back().t_s + 5.0, 4u});
  try {
    check_prediction(rec, load_scenario("kilobot"), calibration(0.01, 0.5));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(": the change at t_s=17"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("after the tracker's last frame"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_recording(rec, load_scenario("kilobot")), Error);
}

}  // namespace
}  // namespace gs::fit
