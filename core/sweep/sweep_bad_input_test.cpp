// SPDX-License-Identifier: MIT
// The bad-input catalogue for sweep files: every malformed file is refused by
// load_sweep_file() with gs::Error naming the file, the line, the key and the reason.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/sweep/sweep_def.h"
#include "core/testing/bad_input.h"

namespace gs::sweep {
namespace {

using test::garbage;

const std::string kHead = "[sweep]\nscenario = \"door\"\nseeds = 2\n";  // lines 1-3
const std::string kOut = "[outputs]\nsummary = [\"outcome.rotation_deg\"]\n";

const std::string& dir() {
  static const std::string d = test::temp_dir("sweepbad");
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  return test::put(dir() + "/" + name + ".toml", text);
}

void load(const std::string& path) { load_sweep_file(path); }

// k parameters of n integer values each (start/stop/step), so the point count is n^k.
std::string many_parameters(int k, long n) {
  std::string s = "[sweep]\nscenario = \"door\"\n";
  const char* keys[] = {"controller.kp_N_per_m", "controller.kd_N_s_per_m", "controller.torque.C",
                        "noise.brownian_force_N"};
  for (int i = 0; i < k; ++i)
    s += std::string("[[parameter]]\nkey = \"") + keys[i] + "\"\nstart = 1\nstop = " + std::to_string(n) +
         "\nstep = 1\n";
  return s + kOut;
}

TEST(SweepBadInput, Catalogue) {
  ASSERT_EQ(load_sweep_file(
                write("good", kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [0.5, 1.0]\n" + kOut))
                .runs(),
            4u);
  const std::vector<test::BadInput> cases = {
      // truncated
      {"truncated_string", "[sweep]\nscenario = \"do", {"@:2: field 'sweep.scenario': "}},
      {"truncated_table",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [0.5, 1.",
       {"@:6: field 'parameter[0].values': "}},
      {"truncated_before_outputs",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [0.5]\n",
       {"@:1:", "field 'outputs'", "missing the [outputs] table"}},
      // wrong types
      {"seeds_text",
       "[sweep]\nscenario = \"door\"\nseeds = \"three\"\n" + kOut,
       {"@:3:", "field 'sweep.seeds'", "expected an integer"}},
      {"scenario_number", "[sweep]\nscenario = 5\n" + kOut, {"@:2:", "field 'sweep.scenario'", "expected a string"}},
      {"values_not_array",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = 0.5\n" + kOut,
       {"@:6:", "field 'parameter[0].values'", "expected an array"}},
      {"values_mixed",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [0.5, \"x\"]\n" + kOut,
       {"@:6:", "parameter[0].values[1]", "one type"}},
      {"unknown_key", kHead + "colour = 1\n" + kOut, {"@:4:", "field 'sweep.colour'", "unknown key"}},
      {"outputs_number",
       kHead + "[outputs]\nsummary = [3]\n",
       {"@:5:", "field 'outputs.summary[0]'", "expected a string"}},
      // NaN and infinity
      {"value_nan",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [0.5, nan]\n" + kOut,
       {"@:6:", "field 'parameter[0].values[1]'", "must be finite"}},
      {"start_inf",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nstart = -inf\nstop = 1\nstep = 0.1\n" + kOut,
       {"@:6:", "field 'parameter[0].start'", "must be finite"}},
      {"quantile_nan",
       kHead + kOut + "[aggregate]\nquantiles = [nan]\n",
       {"@:7:", "aggregate.quantiles[0]", "must be finite"}},
      // negative sizes
      {"seeds_zero",
       "[sweep]\nscenario = \"door\"\nseeds = 0\n" + kOut,
       {"@:3:", "field 'sweep.seeds'", "expected 1..1e7"}},
      {"seeds_negative",
       "[sweep]\nscenario = \"door\"\nseeds = -4\n" + kOut,
       {"@:3:", "field 'sweep.seeds'", "expected 1..1e7"}},
      {"seed_negative",
       "[sweep]\nscenario = \"door\"\nseed = -1\n" + kOut,
       {"@:3:", "field 'sweep.seed'", "must be >= 0"}},
      {"step_zero",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nstart = 0\nstop = 1\nstep = 0\n" + kOut,
       {"@:8:", "field 'parameter[0].step'", "must not be 0"}},
      {"values_empty",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = []\n" + kOut,
       {"@:6:", "field 'parameter[0].values'", "is empty"}},
      // run counts: 10^7 seeds x 20 values, and a product that wraps 64 bits (65536^4 = 2^64)
      {"seeds_1e7_times_20",
       "[sweep]\nscenario = \"door\"\nseeds = 10000000\n[[parameter]]\nkey = \"controller.torque.C\"\nstart = "
       "0.0\nstop = "
       "1.9\nstep = 0.1\n" +
           kOut,
       {"@:1:", "field 'parameter'", "more than 100000000 runs"}},
      {"range_1e8",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nstart = 0\nstop = 1e8\nstep = 1\n" + kOut,
       {"@:8:", "field 'parameter[0].step'", "more than 1e7 values"}},
      {"product_wraps_64_bits", many_parameters(4, 65536), {"@:1:", "more than 100000000 runs"}},
      // times going backwards: a range whose step goes away from its stop
      {"range_backwards",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nstart = 1.0\nstop = 0.0\nstep = 0.1\n" + kOut,
       {"@:8:", "field 'parameter[0].step'", "goes away from stop"}},
      // duplicates
      {"key_twice",
       kHead +
           "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [1]\n[[parameter]]\nkey = "
           "\"controller.torque.C\"\nvalues = "
           "[2]\n" +
           kOut,
       {"@:7:", "field 'parameter[1].key'", "varied twice"}},
      {"output_twice",
       kHead + "[outputs]\nsummary = [\"a.b\", \"a.b\"]\n",
       {"@:5:", "field 'outputs.summary[1]'", "listed twice"}},
      {"duplicate_toml_key",
       "[sweep]\nscenario = \"door\"\nscenario = \"line\"\n" + kOut,
       {"@:3: field 'sweep.scenario': ", "scenario"}},
      {"syntax_in_values",
       kHead + "[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [\n  0.5,\n  0.7 0.9,\n]\n" + kOut,
       {"@:8: field 'parameter[0].values': "}},
      // binary garbage and an empty file
      {"garbage_nul", garbage(2000, 1, 5), {"@:1:", "NUL byte"}},
      {"garbage", garbage(2000, 2), {"@:1:"}},
      {"empty", "", {"@:1:", "field 'sweep'", "missing the [sweep] table"}},
  };
  test::expect_all_refused(cases, dir(), ".toml", load);
}

// The parser does not load the scenario; robot counts of 0 and 10^7 are refused by the
// scenario's own validation when the run's scenario is built (the run is recorded as failed).
TEST(SweepBadInput, RobotCountsAreCheckedPerRun) {
  const SweepDef d = load_sweep_file(write(
      "counts",
      "[sweep]\nscenario = \"door\"\n[[parameter]]\nkey = \"robots.count\"\nvalues = [0, 10000000, 100]\n" + kOut));
  ASSERT_EQ(d.runs(), 3u);
  const std::string base = resolve_base_scenario(d, ".");
  for (std::size_t i : {0u, 1u}) {
    try {
      run_scenario_of(base, run_spec(d, i));
      ADD_FAILURE() << "run " << i << " accepted";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("field 'robots.count'"), std::string::npos) << what;
      EXPECT_NE(what.find("out of range [1, 200000]"), std::string::npos) << what;
    }
  }
  EXPECT_EQ(run_scenario_of(base, run_spec(d, 2)).robots.count, 100);
}

TEST(SweepBadInput, HugeFileIsRefusedBeforeReading) {
  test::expect_1gb_file_refused(dir() + "/sparse_1gb.toml", "[sweep]\nscenario = \"door\" # ", load,
                                {"@", "larger than the 4194304 byte limit"});
}

}  // namespace
}  // namespace gs::sweep
