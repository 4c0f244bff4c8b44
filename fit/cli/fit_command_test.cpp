// SPDX-License-Identifier: MIT
// `globalswarm fit` as a process on a catalogue of malformed recordings: every case exits 2 with
// one message that names the file, the line and the column (or, for a missing file, the file),
// and writes no calibration.toml; too few free-motion samples is an error too.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;
};

// Runs the binary (bounded by coreutils' timeout), stdout and stderr together.
Result run_fit(const std::string& dir, const std::string& out) {
  const std::string cmd = "timeout 60 '" + std::string(GS_BINARY) + "' fit '" + dir + "' --out '" + out + "' 2>&1";
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = ::pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

const char* kRobots = "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6,0.5\n0.1,0,0.5,0.51\n";
const char* kLights = "t_s,mask\n0,1\n5,16\n";
const char* kObject = "t_s,x_m,y_m,theta_rad\n0,0.7,0.6,0.1\n0.1,0.71,0.6,0.11\n";

struct Case {
  const char* name;
  const char* robots;  // nullptr = file absent
  const char* lights;
  const char* object;                 // nullptr = no object.csv
  std::vector<std::string> expected;  // substrings of the message
};

const Case kCases[] = {
    {"no_robots", nullptr, kLights, nullptr, {"missing robots.csv"}},
    {"no_lights", kRobots, nullptr, nullptr, {"missing lights.csv"}},
    {"robots_missing_column", "t_s,id,x_m\n0,0,0.5\n", kLights, nullptr, {"robots.csv:1", "'y_m'"}},
    {"lights_missing_column", kRobots, "t_s,bits\n0,1\n", nullptr, {"lights.csv:1", "'mask'"}},
    {"object_missing_column", kRobots, kLights, "t_s,x_m,y_m\n0,0.7,0.6\n", {"object.csv:1", "'theta_rad'"}},
    {"robots_nan", "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0.1,0,nan,0.5\n", kLights, nullptr, {"robots.csv:3: field 'x_m'"}},
    {"lights_nan", kRobots, "t_s,mask\n0,1\nnan,4\n", nullptr, {"lights.csv:3: field 't_s'"}},
    {"object_nan",
     kRobots,
     kLights,
     "t_s,x_m,y_m,theta_rad\n0,0.7,0.6,0.1\n0.1,0.71,NaN,0.11\n",
     {"object.csv:3: field 'y_m'"}},
    {"robots_backwards",
     "t_s,id,x_m,y_m\n0.2,0,0.5,0.5\n0.1,0,0.5,0.5\n",
     kLights,
     nullptr,
     {"robots.csv:3: field 't_s': time goes backwards"}},
    {"lights_backwards",
     kRobots,
     "t_s,mask\n1,1\n0.5,2\n",
     nullptr,
     {"lights.csv:3: field 't_s': time goes backwards"}},
    {"object_backwards",
     kRobots,
     kLights,
     "t_s,x_m,y_m,theta_rad\n0.1,0.7,0.6,0.1\n0,0.71,0.6,0.11\n",
     {"object.csv:3: field 't_s'"}},
    {"unknown_bits", kRobots, "t_s,mask\n0,1\n1,256\n", nullptr, {"lights.csv:3: field 'mask'", "unknown light bits"}},
    {"negative_bits", kRobots, "t_s,mask\n0,-1\n", nullptr, {"lights.csv:2: field 'mask'", "unknown light bits"}},
    // Well formed, but one light phase and three detections: nothing to identify speed from.
    {"too_few_samples", kRobots, "t_s,mask\n0,1\n", kObject, {"too few free-motion samples to identify speed_mps"}},
    // A light log that runs 4.9 s past the tracker's last frame is not of the same run.
    {"lights_past_tracker",
     kRobots,
     kLights,
     kObject,
     {"lights.csv:3: the change at t_s=5 is after the tracker's last frame"}},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class FitCommandBadRecording : public ::testing::TestWithParam<Case> {};

TEST_P(FitCommandBadRecording, ExitsTwoNamingTheProblemAndWritesNothing) {
  const Case& c = GetParam();
  const fs::path d = fs::path(testing::TempDir()) / ("gs_fitcli_" + std::string(c.name));
  fs::remove_all(d);
  fs::create_directories(d / "rec");
  auto put = [&](const char* name, const char* text) {
    if (text) std::ofstream(d / "rec" / name) << text;
  };
  put("robots.csv", c.robots);
  put("lights.csv", c.lights);
  put("object.csv", c.object);
  const std::string out = (d / "calibration.toml").string();
  const Result r = run_fit((d / "rec").string(), out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("globalswarm: error: ", 0), 0u) << r.output;
  for (const auto& e : c.expected)
    EXPECT_NE(r.output.find(e), std::string::npos) << "want '" << e << "' in: " << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a calibration was written";
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(MalformedRecordings, FitCommandBadRecording, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
