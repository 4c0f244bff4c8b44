// SPDX-License-Identifier: MIT
// `virtual-rig --lockstep` and `validate --program` as processes: the lock-step closed loop gives
// the same recording for the same seed, a host that never answers stops the rig with a clear
// error, a light program appears in lights.csv with its times, a malformed program is an error
// that names the step and the field (and writes nothing), and the fit recovers the virtual rig's
// speed and response time from a lock-step closed-loop recording (`globalswarm fit` as a process).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/recording.h"
#include "core/scenario.h"
#include "core/calibration.h"
#include "hardware/cli/test_process.h"

namespace gs::hardware {
namespace {

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/gs-lockstep-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

struct Proc : TestProcess {
  explicit Proc(std::vector<std::string> args) : TestProcess(GS_BINARY, std::move(args)) {}
};

std::string after(const std::string& line, const std::string& prefix) {
  return line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : std::string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One lock-step closed loop: virtual-rig --lockstep and validate against it; returns validate's
// exit code and its stdout in `out`.
int lockstep_run(const std::string& scenario, const std::string& duration, const std::string& seed,
                 const std::string& rec_dir, const std::vector<std::string>& validate_extra, std::string& out) {
  Proc rig({"virtual-rig", scenario, "--lockstep", "--duration", duration, "--seed", seed, "--wait", "60"});
  if (!rig.wait_lines(2, 60)) {
    out = rig.output();
    return -1;
  }
  std::vector<std::string> args = {"validate",      scenario,
                                   "--port",        after(rig.line(0), "serial "),
                                   "--tracker",     after(rig.line(1), "tracker "),
                                   "--out",         rec_dir,
                                   "--duration",    duration,
                                   "--frame-flush", "0.003"};
  args.insert(args.end(), validate_extra.begin(), validate_extra.end());
  Proc v(args);
  const int code = v.wait(300);
  out = v.output();
  EXPECT_EQ(rig.wait(60), 0) << rig.output();
  return code;
}

TEST(Lockstep, TheSameSeedGivesTheSameRecording) {
  TempDir d;
  std::string out1, out2, out3;
  ASSERT_EQ(lockstep_run("kilobot", "80", "3", d.path + "/a", {}, out1), 0) << out1;
  ASSERT_EQ(lockstep_run("kilobot", "80", "3", d.path + "/b", {}, out2), 0) << out2;
  ASSERT_EQ(lockstep_run("kilobot", "80", "4", d.path + "/c", {}, out3), 0) << out3;
  const std::string ra = slurp(d.path + "/a/robots.csv"), la = slurp(d.path + "/a/lights.csv");
  EXPECT_GT(ra.size(), 100000u);  // 24 robots x 801 frames
  EXPECT_EQ(ra, slurp(d.path + "/b/robots.csv"));
  EXPECT_EQ(la, slurp(d.path + "/b/lights.csv"));
  EXPECT_NE(ra, slurp(d.path + "/c/robots.csv"));
  // The closed loop switched its lights (NE and E as the swarm nears the goal).
  const Recording rec = read_recording(d.path + "/a");
  EXPECT_GE(rec.lights.size(), 10u) << la;
}

TEST(Lockstep, AHostThatNeverAnswersStopsTheRigWithAClearError) {
  Proc rig({"virtual-rig", "kilobot", "--lockstep", "--lockstep-timeout", "0.5", "--duration", "5", "--wait", "0"});
  EXPECT_EQ(rig.wait(60), 3) << rig.output();
  EXPECT_NE(rig.output().find("lock-step: no command from the host on the serial port within 0.5 s"), std::string::npos)
      << rig.output();
}

TEST(Lockstep, AProgramAppearsInLightsCsvWithItsTimes) {
  TempDir d;
  std::string out;
  ASSERT_EQ(
      lockstep_run("kilobot", "60", "1", d.path + "/p", {"--program", "E:10 N+NE:5 0x40:2.5", "--repeat", "2"}, out), 0)
      << out;
  const Recording rec = read_recording(d.path + "/p");
  // Two passes of 17.5 s: the run ends with the program (35 s), before --duration (60 s).
  const std::vector<std::pair<double, unsigned>> want = {{0, 4},    {10, 3},    {15, 64}, {17.5, 4},
                                                         {27.5, 3}, {32.5, 64}, {35, 0}};
  ASSERT_EQ(rec.lights.size(), want.size()) << slurp(d.path + "/p/lights.csv");
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(rec.lights[i].t_s, want[i].first, 1e-6) << i;
    EXPECT_EQ(rec.lights[i].mask, want[i].second) << i;
  }
  EXPECT_NEAR(rec.robots.back().t_s, 35.0, 1e-6);
  EXPECT_EQ(out.find("warning:"), std::string::npos) << out;
}

TEST(Lockstep, ValidateHonoursTheScenariosProgramMasks) {
  TempDir d;
  std::string out;
  ASSERT_EQ(lockstep_run("kilobot", "12", "1", d.path + "/m",
                         {"--set", "kilobot.program_masks=[1,4,16]", "--set", "kilobot.program_period_s=5"}, out),
            0)
      << out;
  const Recording rec = read_recording(d.path + "/m");
  ASSERT_EQ(rec.lights.size(), 4u) << slurp(d.path + "/m/lights.csv");
  EXPECT_EQ(rec.lights[0].mask, 1u);
  EXPECT_NEAR(rec.lights[1].t_s, 5.0, 1e-6);
  EXPECT_EQ(rec.lights[1].mask, 4u);
  EXPECT_NEAR(rec.lights[2].t_s, 10.0, 1e-6);
  EXPECT_EQ(rec.lights[2].mask, 16u);
  EXPECT_EQ(rec.lights[3].mask, 0u);  // off at the end
}

TEST(Lockstep, AMalformedProgramIsAnErrorNamingTheStepAndWritesNothing) {
  TempDir d;
  Proc v({"validate", "kilobot", "--port", "/dev/null", "--tracker", "tcp://127.0.0.1:1", "--out", d.path + "/x",
          "--program", "E:10 N:five"});
  EXPECT_EQ(v.wait(60), 2) << v.output();
  EXPECT_NE(v.output().find("--program: step 2 'N:five': seconds: 'five' is not a positive number of seconds"),
            std::string::npos)
      << v.output();
  EXPECT_FALSE(std::filesystem::exists(d.path + "/x"));
}

TEST(Lockstep, TheFitRecoversTheVirtualRigsRobotsFromAClosedLoopRecording) {
  TempDir d;
  std::string out;
  ASSERT_EQ(lockstep_run("kilobot", "120", "2", d.path + "/k", {}, out), 0) << out;
  Proc fit({"fit", d.path + "/k", "--out", d.path + "/cal.toml"});
  ASSERT_EQ(fit.wait(120), 0) << fit.output();
  const Calibration c = read_calibration(d.path + "/cal.toml");
  ASSERT_TRUE(c.speed_mps.value && c.response_time_s.value) << fit.output();
  std::printf("closed loop, 120 s: speed %.6f (sd %.2g) tau %.4f (sd %.2g), %ld segments\n", *c.speed_mps.value,
              c.speed_mps.sd.value_or(NAN), *c.response_time_s.value, c.response_time_s.sd.value_or(NAN), c.segments);
  EXPECT_NEAR(*c.speed_mps.value, 0.01, 0.05 * 0.01);
  EXPECT_NEAR(*c.response_time_s.value, 0.5, 0.15 * 0.5);
  EXPECT_GT(c.segments, 20);

  // The last 40 s held out: fitted on 80 s, and predicted within 3 cm over the first 30 s of them
  // (measured: 4.6 mm; the swarm gathers at its goal then), with the check in the report.
  Proc held({"fit", d.path + "/k", "--out", d.path + "/held.toml", "--light-delay", "0.0166667", "--holdout", "40",
             "--report", d.path + "/report"});
  ASSERT_EQ(held.wait(120), 0) << held.output();
  const std::string line = "held out from 80.0 s: 24 robots, 40.0 s; swarm mean error max ";
  const auto at = held.output().find(line);
  ASSERT_NE(at, std::string::npos) << held.output();
  const double within10 = std::stod(held.output().substr(at + line.size()));
  const auto w30 = held.output().find(" m within 30 s", at);
  ASSERT_NE(w30, std::string::npos) << held.output();
  const double within30 = std::stod(held.output().substr(held.output().rfind(", ", w30) + 2));
  std::printf("held out 40 s: swarm mean within %.4f m over 10 s, %.4f m over 30 s\n", within10, within30);
  EXPECT_LT(within30, 0.03);
  EXPECT_LE(within10, within30);
  EXPECT_NEAR(read_calibration(d.path + "/held.toml").time_span_s, 80.0, 1e-6);
  const std::string csv = slurp(d.path + "/report/holdout.csv");
  EXPECT_EQ(csv.rfind("window,t0_s,t_s,mean_error_m,spread_error_m", 0), 0u) << csv.substr(0, 200);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 400);  // 401 frames of the window
  EXPECT_NE(slurp(d.path + "/report/index.html").find("Held-out windows"), std::string::npos);
}

// A closed-loop rig-door run: stage 1 recovers the robots from the free stretches, and stage 2,
// which replays the hinged door on its pivot, says the friction is not identifiable and why
// (exit 3, the calibration written without a friction value).
TEST(Lockstep, OnAClosedLoopDoorRunStage2SaysTheFrictionIsNotIdentifiable) {
  TempDir d;
  std::string out;
  ASSERT_EQ(lockstep_run("rig-door", "60", "1", d.path + "/door", {"--set", "controller.torque.C=0.5"}, out), 0) << out;
  Proc fit(
      {"fit", d.path + "/door", "--out", d.path + "/cal.toml", "--scenario", "rig-door", "--light-delay", "0.0166667"});
  ASSERT_EQ(fit.wait(120), 3) << fit.output();
  EXPECT_NE(fit.output().find("ground_friction not identifiable: a hinged door's pushes do not tell frictions apart"),
            std::string::npos)
      << fit.output();
  const Calibration c = read_calibration(d.path + "/cal.toml");
  ASSERT_TRUE(c.speed_mps.value && c.response_time_s.value) << fit.output();
  EXPECT_NEAR(*c.speed_mps.value, 0.01, 0.05 * 0.01);
  EXPECT_NEAR(*c.response_time_s.value, 0.5, 0.15 * 0.5);
  EXPECT_TRUE(c.has_object);
  EXPECT_FALSE(c.ground_friction.value);
  EXPECT_NE(c.ground_friction.status.find("not identifiable"), std::string::npos) << c.ground_friction.status;
}

}  // namespace
}  // namespace gs::hardware
