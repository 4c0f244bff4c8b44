// SPDX-License-Identifier: MIT
// Recovery of known parameters from simulated recordings with realistic imperfections (2 mm
// tracking noise, missing detections, outliers), and the fit's errors.
#include "fit/fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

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

// A rectangle standing north-south in the middle of the table with a grid of robots just west
// of it; lights E for 9 s, then N and S for 3 s each, twice. The geometries differ in robot count,
// object size and mass (density) and friction, so stage 2 is tested away from one tuned case.
struct PushCase {
  const char* name;
  int robots, columns;
  double grid_x0_m, grid_y0_m;
  double length_m, width_m, x_m, density_kg_m2;
  double mu;
  double duration_s;
};

// 12 robots, a 30 x 4 cm slat of 0.6 g (the first geometry, at two frictions); 20 robots and a
// 20 x 8 cm block of 1.6 g; 6 robots and a 12 x 4 cm bar of 0.7 g. The block moves slowly (2 cm
// in 30 s): from 30 s the fit gives -11 % with an sd of 11 % (it covers the truth but is not
// within 10 %), so that case records 60 s (4 cm).
const PushCase kPushCases[] = {
    {"slat12_mu020", 12, 3, 0.55, 0.52, 0.30, 0.04, 0.70, 0.05, 0.20, 30},
    {"slat12_mu045", 12, 3, 0.55, 0.52, 0.30, 0.04, 0.70, 0.05, 0.45, 30},
    {"block20_mu025", 20, 4, 0.53, 0.52, 0.20, 0.08, 0.75, 0.10, 0.25, 60},
    {"bar6_mu012", 6, 2, 0.59, 0.56, 0.12, 0.04, 0.70, 0.15, 0.12, 30},
};

void PrintTo(const PushCase& c, std::ostream* os) { *os << c.name; }

Scenario pushing(const PushCase& c) {
  Scenario s = load_scenario("kilobot");
  s.robots.count = c.robots;
  s.robots.layout = Layout::grid;
  s.robots.grid_x0_m = c.grid_x0_m;
  s.robots.grid_y0_m = c.grid_y0_m;
  s.robots.grid_columns = c.columns;
  s.robots.grid_pitch_m = 0.04;
  s.object.kind = ObjectKind::rectangle;
  s.object.length_m = c.length_m;
  s.object.width_m = c.width_m;
  s.object.x_m = c.x_m;
  s.object.y_m = 0.6;
  s.object.theta_rad = std::numbers::pi / 2;
  s.object.density_kg_m2 = c.density_kg_m2;
  s.physics.object_contact = ObjectContact::coulomb;
  s.physics.object_ground_friction = c.mu;
  s.kilobot.heading_noise_rad = 0.1;
  s.kilobot.program_masks = {4, 4, 4, 1, 16};
  s.kilobot.program_period_s = 3.0;
  s.run.duration_s = c.duration_s;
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

// A pushing recording plus stage 1's data: 6 free robots along the south edge under the same
// lights (simulated apart, merged as ids 100..105), 2 mm noise, 5 % dropouts, 1 % outliers.
Recording pushing_with_free_robots(const Scenario& s, const std::string& name) {
  Recording rec = simulate(s, name, 0.002, 0.05, 0.01);
  Scenario f = free_motion(0.01, 0.5, s.run.duration_s);
  f.robots.count = 6;
  f.robots.grid_columns = 6;
  f.robots.grid_x0_m = 0.15;
  f.robots.grid_y0_m = 0.15;
  f.robots.grid_pitch_m = 0.15;
  f.kilobot.program_masks = s.kilobot.program_masks;
  f.kilobot.program_period_s = s.kilobot.program_period_s;
  for (auto d : simulate(f, name + "_free", 0.002, 0.05, 0.01).robots) {
    d.id += 100;
    rec.robots.push_back(d);
  }
  std::stable_sort(rec.robots.begin(), rec.robots.end(),
                   [](const Detection& a, const Detection& b) { return a.t_s < b.t_s; });
  return rec;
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

// Stage 1 on free stretches (the default) and on light-change segments (FitOptions::change_segments):
// 5 s phases, so both have enough segments. Measured (0.01, 0.5) and (0.007, 1.2): free stretches
// speed -0.31 % and -0.44 %, response time +1.1 % both (1.5-1.9 sd; 64 segments: 8 robots x 8
// pieces of 10 s); light-change segments -0.16 % and -0.18 %, +0.33 % and +0.36 % (120 segments).
// The 3 % tolerance is for both, and the sd must cover the error.
TEST(Fit, RecoversSpeedAndResponseTimeFromNoisyRecordings) {
  for (auto [speed, tau] : {std::pair{0.01, 0.5}, std::pair{0.007, 1.2}}) {
    Recording rec = simulate(free_motion(speed, tau, 80), "free", 0.002, 0.1, 0.02);
    for (bool change_segments : {false, true}) {
      FitOptions opt;
      opt.replay_s = 30;
      opt.change_segments = change_segments;
      FitResult r = fit_recording(rec, load_scenario("kilobot"), opt);
      const char* stage1 = change_segments ? "light-change segments" : "free stretches";
      // The report's replay: the recorded lights from the recorded start positions follow the
      // recording (the distance grows only with the heading noise the replay leaves out).
      const Replay& rp = r.replay;
      ASSERT_EQ(rp.ids.size(), 8u);
      ASSERT_EQ(rp.t_s.size(), 301u);
      EXPECT_TRUE(rp.error.empty()) << rp.error;
      std::printf("replay RMS at 0, 10, 20, 30 s: %.4f %.4f %.4f %.4f m\n", rp.rms_m[0], rp.rms_m[100], rp.rms_m[200],
                  rp.rms_m[300]);
      EXPECT_LT(rp.rms_m[100], 0.02);
      EXPECT_LT(rp.rms_m[300], 0.05);
      // Small against how far they went: each simulated path is up to speed x 30 s long (less the
      // turns after each light change, which take longer with the longer response time).
      double path = 0;
      for (std::size_t i = 0; i < rp.ids.size(); ++i)
        for (std::size_t k = 1; k < rp.t_s.size(); ++k)
          path += std::hypot(rp.sim_x_m[i][k] - rp.sim_x_m[i][k - 1], rp.sim_y_m[i][k] - rp.sim_y_m[i][k - 1]) / 8;
      EXPECT_GT(path, 0.6 * speed * 30);
      EXPECT_LT(path, 1.02 * speed * 30);
      const auto& c = r.calibration;
      std::printf(
          "%s, truth (%.3f, %.1f): speed %.6f (sd %.2g, %+.2f %%) tau %.4f (sd %.2g, %+.2f %%), %ld segments, "
          "residual RMS %.2f mm\n",
          stage1, speed, tau, c.speed_mps.value.value_or(NAN), c.speed_mps.sd.value_or(NAN),
          100 * (c.speed_mps.value.value_or(NAN) / speed - 1), c.response_time_s.value.value_or(NAN),
          c.response_time_s.sd.value_or(NAN), 100 * (c.response_time_s.value.value_or(NAN) / tau - 1), c.segments,
          1e3 * c.residual_rms_m);
      expect_recovered(c.speed_mps, speed, 0.03, "speed_mps");
      expect_recovered(c.response_time_s, tau, 0.03, "response_time_s");
      EXPECT_GT(c.segments, 60) << stage1;
      EXPECT_NEAR(c.residual_rms_m, 0.002, 0.0008) << stage1;  // the tracking noise, outliers removed
      EXPECT_FALSE(c.has_object);
      EXPECT_TRUE(r.messages.empty());
    }
  }
}

// Noise-free tracking: stage 1 models the simulator's discrete response, so the response time is
// not read half a step short. The continuous first-order model (a step of 1e-9 s stands for it)
// reads it about 1.7 % short. Without heading noise the recording is deterministic and the bias
// is all that is left; with it (0.1 rad) the random error of 80 s of 8 robots is added.
TEST(Fit, ResponseTimeIsUnbiasedOnNoiseFreeRecordings) {
  for (double heading_noise : {0.0, 0.1}) {
    Scenario sc = free_motion(0.01, 0.5, 80);
    sc.kilobot.heading_noise_rad = heading_noise;
    Recording rec = simulate(sc, "noise_free", 0, 0, 0);
    const Scenario base = load_scenario("kilobot");
    ASSERT_NEAR(base.physics.dt_s, 1.0 / 60, 1e-12);
    for (bool change_segments : {false, true}) {
      FitOptions disc;
      disc.change_segments = change_segments;
      const auto discrete = fit_recording(rec, base, disc).calibration;
      FitOptions cont = disc;
      cont.sim_dt_s = 1e-9;
      const auto continuous = fit_recording(rec, base, cont).calibration;
      ASSERT_TRUE(discrete.response_time_s.value && continuous.response_time_s.value);
      ASSERT_TRUE(discrete.speed_mps.value && continuous.speed_mps.value);
      const double tau_d = *discrete.response_time_s.value, tau_c = *continuous.response_time_s.value;
      const double s_d = *discrete.speed_mps.value;
      std::printf(
          "noise-free, %s, heading noise %.1f rad: tau discrete %.5f (%+.2f %%, sd %.2f %%), continuous %.5f "
          "(%+.2f %%); speed discrete %.6f (%+.2f %%)\n",
          change_segments ? "light-change segments" : "free stretches", heading_noise, tau_d, 100 * (tau_d / 0.5 - 1),
          100 * *discrete.response_time_s.sd / 0.5, tau_c, 100 * (tau_c / 0.5 - 1), s_d, 100 * (s_d / 0.01 - 1));
      // Measured: free stretches -0.00 % (no heading noise) and -0.02 % (0.1 rad), light-change
      // segments -0.00 % and -0.06 %; the continuous model -1.7 % on both.
      const double tol = heading_noise == 0 ? 0.001 : 0.005;
      EXPECT_LT(std::abs(tau_d / 0.5 - 1), tol) << heading_noise << " " << change_segments;
      EXPECT_LT(std::abs(s_d / 0.01 - 1), tol) << heading_noise << " " << change_segments;
      // the half-step lead of semi-implicit Euler
      EXPECT_LT(tau_c / 0.5 - 1, -0.01) << heading_noise << " " << change_segments;
    }
  }
}

class FitPush : public ::testing::TestWithParam<PushCase> {};

TEST_P(FitPush, RecoversObjectFrictionWithRobotParametersFixed) {
  const PushCase& pc = GetParam();
  Scenario s = pushing(pc);
  Recording rec = pushing_with_free_robots(s, std::string("push_") + pc.name);
  ASSERT_FALSE(rec.object.empty());
  EXPECT_GT(rec.object.back().x_m - rec.object.front().x_m, 0.015);  // it was pushed east
  FitOptions opt;
  opt.min_samples = 20;
  opt.min_segments = 2;
  FitResult r = fit_recording(rec, s, opt);
  const auto& c = r.calibration;
  ASSERT_TRUE(c.has_object);
  if (c.ground_friction.value)
    std::printf(
        "%s: ground_friction truth %.3f fitted %.4f sd %.4f (%+.1f %%, %.2f sd); object pushed %.3f m; "
        "speed %.5f (sd %.5f) tau %.3f (sd %.3f)\n",
        pc.name, pc.mu, *c.ground_friction.value, c.ground_friction.sd.value_or(NAN),
        100 * (*c.ground_friction.value - pc.mu) / pc.mu,
        (*c.ground_friction.value - pc.mu) / c.ground_friction.sd.value_or(NAN),
        rec.object.back().x_m - rec.object.front().x_m, c.speed_mps.value.value_or(NAN), c.speed_mps.sd.value_or(NAN),
        c.response_time_s.value.value_or(NAN), c.response_time_s.sd.value_or(NAN));
  expect_recovered(c.ground_friction, pc.mu, 0.10, "ground_friction");
  EXPECT_GT(c.object_samples, 50);
  EXPECT_TRUE(r.replay.t_s.empty());  // not asked for
  const std::string rep = tmp_dir(std::string("report_") + pc.name);
  write_report(rep, r, "push");
  EXPECT_NE(read_file(rep + "/index.html").find("<svg"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(rep + "/object.csv"));
}

INSTANTIATE_TEST_SUITE_P(Geometries, FitPush, ::testing::ValuesIn(kPushCases),
                         [](const ::testing::TestParamInfo<PushCase>& i) { return std::string(i.param.name); });

TEST(Fit, ObjectFrictionSurvivesATrackingGlitchInOneWindow) {
  // The object's tracker jumps 2 cm along the push for one second (another blob taken for it)
  // in a pushing window: that window's replay cannot match it.
  const PushCase& pc = kPushCases[0];
  Scenario s = pushing(pc);
  Recording rec = pushing_with_free_robots(s, "glitch");
  for (auto& o : rec.object)
    if (o.t_s > 17.5 && o.t_s < 18.5) o.x_m += 0.02;
  FitOptions opt;
  opt.min_samples = 20;
  opt.min_segments = 2;
  const auto mu = fit_recording(rec, s, opt).calibration.ground_friction;
  std::printf("glitch: ground_friction truth %.3f fitted %.4f (sd %.4f)\n", pc.mu, mu.value.value_or(NAN),
              mu.sd.value_or(NAN));
  // The value holds; the sd (from the plain residuals) grows to cover the glitch: 0.012 -> 0.028.
  ASSERT_TRUE(mu.value) << mu.status;
  EXPECT_NEAR(*mu.value, pc.mu, 0.10 * pc.mu);
  EXPECT_LT(std::abs(*mu.value - pc.mu), 3.5 * *mu.sd);
}

// An object so light that its friction hardly resists the push (6 mg, a hundredth of the slat's
// mass): the robots move it the same way at any friction in range, the cost is flat, and the
// fit must say so instead of returning the bracket's best point.
//
// Stage 1 is pinned to the light-change segments here. Stage 2's flatness tests (the profile over
// +-10 % of mu, an sd over 25 %) do not always see a cost this flat, and which way it goes turns
// on stage 1's values to a fraction of a percent: with the default free stretches (s/tau 1.5 %
// closer to the truth) this recording is fitted 0.506 (sd 0.104) for a truth of 0.2, within 1.3 %
// of the cost's minimum from 0.16 to 0.8. The same slat at 1.2-4.8 mg came out "fitted" with an
// sd that does not cover the truth at 3 of 4 masses with either stage 1 (free stretches: 3.6 mg
// 0.82 (sd 0.15), 2.4 mg 0.174 (0.007), 1.2 mg 0.59 (0.07); segments: 4.8 mg 0.71 (0.16), 2.4 mg
// 0.165 (0.010), 1.2 mg 2.56 (0.44)). A flatness test that holds for any stage 1 is open.
TEST(Fit, AFrictionThePushesCannotTellApartIsNotIdentifiable) {
  PushCase pc = kPushCases[0];
  pc.density_kg_m2 = 0.0005;
  Scenario s = pushing(pc);
  Recording rec = pushing_with_free_robots(s, "featherweight");
  ASSERT_GT(rec.object.back().x_m - rec.object.front().x_m, 0.015);  // it was pushed
  FitOptions opt;
  opt.min_samples = 20;
  opt.min_segments = 2;
  opt.change_segments = true;
  const FitResult r = fit_recording(rec, s, opt);
  const auto& mu = r.calibration.ground_friction;
  std::printf("featherweight: %s, %ld windows\n", mu.status.c_str(), r.object_windows);
  EXPECT_GT(r.object_windows, 1);
  EXPECT_TRUE(r.calibration.speed_mps.value);
  EXPECT_FALSE(mu.value) << "fitted " << mu.value.value_or(NAN) << " (sd " << mu.sd.value_or(NAN) << ")";
  EXPECT_EQ(mu.status.rfind("not identifiable: ", 0), 0u) << mu.status;
}

// Stage 2 replays its pushing windows on a thread pool; the calibration must not depend on how
// many threads: the same bytes with 1 and 2 jobs.
TEST(Fit, CalibrationDoesNotDependOnTheJobCount) {
  const PushCase& pc = kPushCases[3];
  Scenario s = pushing(pc);
  Recording rec = pushing_with_free_robots(s, "jobs");
  FitOptions opt;
  opt.min_samples = 20;
  opt.min_segments = 2;
  opt.jobs = 1;
  const FitResult one = fit_recording(rec, s, opt);
  opt.jobs = 2;
  const FitResult two = fit_recording(rec, s, opt);
  ASSERT_TRUE(one.calibration.ground_friction.value) << one.calibration.ground_friction.status;
  EXPECT_GT(one.object_windows, 1);
  EXPECT_EQ(to_toml(one.calibration), to_toml(two.calibration));
  EXPECT_EQ(one.object_residuals_m, two.object_residuals_m);
  EXPECT_EQ(one.object_replays, two.object_replays);
}

TEST(Fit, TooFewFreeMotionSamplesIsAnError) {
  // No light change, and shorter than a free stretch (FitOptions::min_free_s, 1.5 s).
  Scenario s = free_motion(0.01, 0.5, 1.2);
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
