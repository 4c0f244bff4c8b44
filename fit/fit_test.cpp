// SPDX-License-Identifier: MIT
// Recovery of known parameters from simulated recordings with realistic imperfections (2 mm
// tracking noise, missing detections, outliers), and the fit's errors.
#include "fit/fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run.h"

namespace gs::fit {
namespace {

std::string tmp_dir(const std::string& name) {
  auto d = std::filesystem::path(testing::TempDir()) / ("gs_fit_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

// 8 robots spread over the table, a light program N, E, S, W, NE, SW, SE, NW, 5 s each.
Scenario free_motion(double speed, double tau, double duration_s) {
  Scenario s = load_scenario("kilobot");
  s.robots.count = 8;
  s.robots.layout = Layout::grid;
  s.robots.grid_x0_m = 0.3;
  s.robots.grid_y0_m = 0.35;
  s.robots.grid_columns = 4;
  s.robots.grid_pitch_m = 0.3;
  s.kilobot.speed_mps = speed;
  s.kilobot.response_time_s = tau;
  s.kilobot.heading_noise_rad = 0.1;
  s.kilobot.program_masks = {1, 4, 16, 64, 2, 32, 8, 128};
  s.kilobot.program_period_s = 5.0;
  s.run.duration_s = duration_s;
  return s;
}

// 12 robots pushing a light rectangle east, and 6 free robots along the south edge; lights E for
// 9 s, then N and S for 3 s each.
Scenario pushing(double mu) {
  Scenario s = load_scenario("kilobot");
  s.robots.count = 12;
  s.robots.layout = Layout::grid;
  s.robots.grid_x0_m = 0.55;
  s.robots.grid_y0_m = 0.52;
  s.robots.grid_columns = 3;
  s.robots.grid_pitch_m = 0.04;
  s.object.kind = ObjectKind::rectangle;
  s.object.length_m = 0.3;
  s.object.width_m = 0.04;
  s.object.x_m = 0.70;
  s.object.y_m = 0.6;
  s.object.theta_rad = kPi / 2;
  s.object.density_kg_m2 = 0.05;
  s.physics.object_contact = ObjectContact::coulomb;
  s.physics.object_ground_friction = mu;
  s.kilobot.heading_noise_rad = 0.1;
  s.kilobot.program_masks = {4, 4, 4, 1, 16};
  s.kilobot.program_period_s = 3.0;
  s.run.duration_s = 30;
  return s;
}

Recording simulate(Scenario s, const std::string& name, double noise, double dropout, double outliers,
                   const std::vector<Vec2>& extra = {}) {
  RecordOptions ro;
  ro.dir = tmp_dir(name);
  ro.noise_m = noise;
  ro.dropout = dropout;
  ro.outliers = outliers;
  ro.object_noise_m = noise / 2;
  ro.seed = 7;
  std::unique_ptr<RunObserver> rec = make_recorder(s, ro);
  RunOptions o;
  o.quiet = true;
  o.observers.push_back(rec.get());
  run_scenario(s, o);
  return read_recording(ro.dir);
}

void expect_recovered(const CalibratedValue& v, double truth, double rel_tol, const char* name) {
  ASSERT_TRUE(v.value) << name << ": " << v.status;
  ASSERT_TRUE(v.sd) << name;
  EXPECT_EQ(v.status, "fitted");
  EXPECT_NEAR(*v.value, truth, rel_tol * truth) << name;
  EXPECT_LT(std::abs(*v.value - truth), 3.5 * *v.sd) << name << ": sd " << *v.sd << " does not cover the truth";
  EXPECT_GT(*v.sd, 0) << name;
  EXPECT_LT(*v.sd, 0.1 * truth) << name;
}

TEST(Fit, RecoversSpeedAndResponseTimeFromNoisyRecordings) {
  for (auto [speed, tau] : {std::pair{0.01, 0.5}, std::pair{0.007, 1.2}}) {
    Recording rec = simulate(free_motion(speed, tau, 80), "free", 0.002, 0.1, 0.02);
    FitResult r = fit_recording(rec, load_scenario("kilobot"));
    const auto& c = r.calibration;
    expect_recovered(c.speed_mps, speed, 0.03, "speed_mps");
    expect_recovered(c.response_time_s, tau, 0.03, "response_time_s");
    EXPECT_GT(c.segments, 60);
    EXPECT_NEAR(c.residual_rms_m, 0.002, 0.0008);  // the tracking noise, outliers removed
    EXPECT_FALSE(c.has_object);
    EXPECT_TRUE(r.messages.empty());
  }
}

TEST(Fit, RecoversObjectFrictionWithRobotParametersFixed) {
  for (const double mu : {0.2, 0.45}) {
  Scenario s = pushing(mu);
  Recording rec = simulate(s, "push", 0.002, 0.05, 0.01);
  // Stage 1 data: 6 free robots along the south edge under the same lights (simulated apart,
  // merged as ids 100..105).
  Scenario f = free_motion(0.01, 0.5, s.run.duration_s);
  f.robots.count = 6;
  f.robots.grid_columns = 6;
  f.robots.grid_x0_m = 0.15;
  f.robots.grid_y0_m = 0.15;
  f.robots.grid_pitch_m = 0.15;
  f.kilobot.program_masks = s.kilobot.program_masks;
  f.kilobot.program_period_s = s.kilobot.program_period_s;
  Recording free = simulate(f, "push_free", 0.002, 0.05, 0.01);
  for (auto d : free.robots) {
    d.id += 100;
    rec.robots.push_back(d);
  }
  std::stable_sort(rec.robots.begin(), rec.robots.end(), [](const Detection& a, const Detection& b) { return a.t_s < b.t_s; });
  ASSERT_FALSE(rec.object.empty());
  EXPECT_GT(rec.object.back().x_m - rec.object.front().x_m, 0.015);  // it was pushed east
  FitOptions opt;
  opt.min_samples = 20;
  opt.min_segments = 2;
  FitResult r = fit_recording(rec, s, opt);
  const auto& c = r.calibration;
  ASSERT_TRUE(c.has_object);
  expect_recovered(c.ground_friction, mu, 0.10, "ground_friction");
  EXPECT_GT(c.object_samples, 50);
  const std::string rep = tmp_dir("report");
  write_report(rep, r, "push");
  EXPECT_NE(read_file(rep + "/index.html").find("<svg"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(rep + "/object.csv"));
  }
}

TEST(Fit, TooFewFreeMotionSamplesIsAnError) {
  Scenario s = free_motion(0.01, 0.5, 4.5);  // no light change
  Recording rec = simulate(s, "short", 0.002, 0, 0);
  try {
    fit_recording(rec, load_scenario("kilobot"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("too few free-motion samples to identify speed_mps and response_time_s"),
              std::string::npos)
        << e.what();
  }
}

TEST(Fit, AnObjectThatNeverMovesLeavesFrictionUnidentified) {
  Scenario s = free_motion(0.01, 0.5, 60);
  s.object.kind = ObjectKind::rectangle;
  s.object.length_m = 0.1;
  s.object.width_m = 0.04;
  s.object.x_m = 0.75;
  s.object.y_m = 1.0;
  s.object.theta_rad = 0;
  s.physics.object_contact = ObjectContact::coulomb;
  Recording rec = simulate(s, "still", 0.002, 0, 0);
  FitResult r = fit_recording(rec, s);
  EXPECT_TRUE(r.calibration.speed_mps.value);
  EXPECT_FALSE(r.calibration.ground_friction.value);
  EXPECT_NE(r.calibration.ground_friction.status.find("not identifiable: "), std::string::npos)
      << r.calibration.ground_friction.status;
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_NE(to_toml(r.calibration).find("ground_friction_status = \"not identifiable"), std::string::npos);
}

}  // namespace
}  // namespace gs::fit
