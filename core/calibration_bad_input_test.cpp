// SPDX-License-Identifier: MIT
// The bad-input catalogue for calibration.toml: every malformed file is refused by
// read_calibration() with gs::Error naming the file, the line, the key and the reason.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/calibration.h"
#include "core/error.h"
#include "core/testing/bad_input.h"

namespace gs {
namespace {

using test::garbage;

const char* kGood =
    "[robot]\nspeed_mps = 0.01\nspeed_mps_sd = 0.001\nresponse_time_s = 0.5\n"
    "[object]\nground_friction = 0.3\n[fit]\nresidual_rms_m = 0.002\nsamples = 100\nsegments = 4\n";

const std::string& dir() {
  static const std::string d = test::temp_dir("calbad");
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  return test::put(dir() + "/" + name + ".toml", text);
}

void load(const std::string& path) { read_calibration(path); }

TEST(CalibrationBadInput, Catalogue) {
  {
    Calibration c = read_calibration(write("good", kGood));
    ASSERT_TRUE(c.speed_mps.value);
    EXPECT_EQ(*c.speed_mps.value, 0.01);
    EXPECT_EQ(c.samples, 100);
  }
  const std::string good(kGood);
  const std::vector<test::BadInput> cases = {
      // truncated
      {"truncated_value", "[robot]\nspeed_mps = 0.01\nresponse_time_s = ", {"@:3:", "field 'robot.response_time_s'"}},
      {"truncated_header", "[robot]\nspeed_mps = 0.01\n[obj", {"@:3:", "field 'obj'"}},
      {"truncated_string",
       "[robot]\nspeed_mps = 0.01\nspeed_mps_status = \"fitt",
       {"@:3:", "field 'robot.speed_mps_status'"}},
      // wrong types
      {"speed_text", "[robot]\nspeed_mps = \"fast\"\n", {"@:2:", "field 'robot.speed_mps'", "expected a number"}},
      {"status_number",
       "[robot]\nspeed_mps = 0.01\nspeed_mps_status = 1\n",
       {"@:3:", "field 'robot.speed_mps_status'", "expected a string"}},
      {"section_value", "robot = 0.01\n", {"@:1:", "field 'robot'", "unknown section"}},
      {"unknown_section", "[robots]\nspeed_mps = 0.01\n", {"@:1:", "field 'robots'", "unknown section"}},
      {"unknown_key", "[robot]\nspeed_mps = 0.01\nspeed = 1\n", {"@:3:", "field 'robot.speed'", "unknown key"}},
      {"samples_text",
       good + "object_samples = \"many\"\n",
       {"@:11:", "field 'fit.object_samples'", "expected a number"}},
      {"samples_fraction",
       "[robot]\nspeed_mps = 0.01\n[fit]\nsamples = 10.5\n",
       {"@:4:", "field 'fit.samples'", "not a count"}},
      // NaN and infinity
      {"speed_nan", "[robot]\nspeed_mps = nan\n", {"@:2:", "field 'robot.speed_mps'", "must be finite"}},
      {"tau_inf", "[robot]\nresponse_time_s = inf\n", {"@:2:", "field 'robot.response_time_s'", "must be finite"}},
      {"sd_nan",
       "[robot]\nspeed_mps = 0.01\nspeed_mps_sd = nan\n",
       {"@:3:", "field 'robot.speed_mps_sd'", "must be finite"}},
      {"rms_inf",
       "[robot]\nspeed_mps = 0.01\n[fit]\nresidual_rms_m = -inf\n",
       {"@:4:", "field 'fit.residual_rms_m'", "must be finite"}},
      // negative sizes and out-of-range values
      {"speed_negative", "[robot]\nspeed_mps = -0.01\n", {"@:2:", "field 'robot.speed_mps'", "out of range"}},
      {"tau_zero", "[robot]\nresponse_time_s = 0\n", {"@:2:", "field 'robot.response_time_s'", "out of range"}},
      {"sd_negative",
       "[robot]\nspeed_mps = 0.01\nspeed_mps_sd = -0.001\n",
       {"@:3:", "field 'robot.speed_mps_sd'", "cannot be negative"}},
      {"friction_negative",
       "[object]\nground_friction = -0.3\n",
       {"@:2:", "field 'object.ground_friction'", "out of range"}},
      {"samples_negative",
       "[robot]\nspeed_mps = 0.01\n[fit]\nsamples = -3\n",
       {"@:4:", "field 'fit.samples'", "not a count"}},
      {"samples_huge",
       "[robot]\nspeed_mps = 0.01\n[fit]\nsegments = 1e300\n",
       {"@:4:", "field 'fit.segments'", "not a count"}},
      // duplicates
      {"duplicate_key", "[robot]\nspeed_mps = 0.01\nspeed_mps = 0.02\n", {"@:3:", "speed_mps"}},
      // binary garbage, nothing to apply, empty
      {"garbage_nul", garbage(3000, 7, 7), {"@:1:", "NUL byte"}},
      {"garbage", garbage(3000, 8), {"@:"}},
      {"nothing_identified",
       "[robot]\nspeed_mps_status = \"not identifiable: no free motion\"\n",
       {"@:", "no identified value"}},
      {"empty", "", {"@:", "no identified value"}},
  };
  test::expect_all_refused(cases, dir(), ".toml", load);
}

TEST(CalibrationBadInput, HugeFileIsRefusedBeforeReading) {
  test::expect_1gb_file_refused(dir() + "/sparse_1gb.toml", "[robot]\nspeed_mps = 0.01\n# ", load,
                                {"@", "larger than the 4194304 byte limit"});
  const std::string line =
      write("long_line", "[robot]\nspeed_mps = 0.01\nspeed_mps_status = \"" + std::string(5 << 20, 's') + "\"\n");
  test::expect_refused([&] { load(line); }, line, {"@", "larger than the 4194304 byte limit"}, "long_line");
}

}  // namespace
}  // namespace gs
