// SPDX-License-Identifier: MIT
// Files written before each controller type had its own table keep working. The run folders in
// core/testdata/flat_keys/ were written by globalswarm 0.1.0, whose scenario.toml lists the 40
// flat [controller] keys; each is read into its new place (every table that has the setting),
// with the warnings docs/scenarios.md describes, and runs bit for bit as it did then.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run.h"
#include "core/scenario.h"

namespace gs {
namespace {

namespace fs = std::filesystem;
const std::string kDir = "core/testdata/flat_keys/";

// How each fixture was made: `globalswarm run NAME --duration 0.25 --robots-every 15 [--set ...]`
// (kilobot: 0.5 s).
struct Fixture {
  const char* dir;
  const char* builtin;
  std::vector<std::string> sets;
  std::size_t key_lines;  // old keys its controller reads: one warning line each
  double duration_s = 0.25;
};
const std::vector<Fixture>& fixtures() {
  static const std::vector<Fixture> f = {
      {"door", "door", {}, 2},
      // Written when the preset's Alg. 2 was the extended variant, which the folder still runs.
      {"pose", "pose", {"controller.pose.variant=extended"}, 12},
      {"pose-naive", "pose-naive", {}, 11},
      {"line", "line", {}, 9},
      {"orientation", "orientation", {"controller.orientation.law=fixed-point"}, 11},
      {"translation", "translation", {}, 4},
      {"kilobot", "kilobot", {}, 2, 0.5},
  };
  return f;
}

std::string tmp_dir(const std::string& name) {
  auto d = fs::path(testing::TempDir()) / ("gs_compat_" + name);
  fs::remove_all(d);
  return d.string();
}

TEST(FlatKeys, RunFoldersReadAsTheScenarioThatWroteThem) {
  for (const auto& f : fixtures()) {
    ScenarioWarnings w;
    const Scenario old = load_scenario_file(kDir + f.dir + "/scenario.toml", {}, &w);
    std::vector<std::string> sets = {fmt::format("run.duration_s={}", f.duration_s), "run.robots_every=15"};
    sets.insert(sets.end(), f.sets.begin(), f.sets.end());
    ScenarioWarnings none;
    const Scenario now = load_scenario(f.builtin, sets, &none);
    // (The fixed-point law reads neither of the eq. (6) gains that orientation.toml sets; the
    // extended Alg. 2 does not read pose.toml's [controller.pose.steer].)
    EXPECT_EQ(none.size(), f.sets.empty() ? 0u : 1u) << f.dir;
    // Everything the run reads is the same, bit for bit.
    EXPECT_EQ(to_toml(old), to_toml(now)) << f.dir;
    // One line per old key that the controller reads, naming the new key; one for the rest.
    ASSERT_EQ(w.size(), f.key_lines + 1) << f.dir;
    const std::string table = std::string("controller.") + to_string(now.controller.type) + ".";
    for (std::size_t i = 0; i < f.key_lines; ++i) {
      EXPECT_EQ(w[i].source, kDir + f.dir + "/scenario.toml");
      EXPECT_GT(w[i].line, 60) << w[i].text();
      EXPECT_EQ(w[i].field.rfind("controller.", 0), 0u) << w[i].text();
      EXPECT_NE(w[i].message.find("an old key, read as " + table), std::string::npos) << w[i].text();
      if (i > 0) {
        EXPECT_LT(w[i - 1].line, w[i].line) << "in file order";
      }
    }
    EXPECT_EQ(w.back().line, 0);
    EXPECT_NE(w.back().message.find("settings not read by this scenario"), std::string::npos) << w.back().text();
    EXPECT_NE(w.back().message.find("`globalswarm scenarios --show " + kDir + f.dir + "/scenario.toml`"),
              std::string::npos)
        << w.back().text();
  }
}

TEST(FlatKeys, RunFoldersRunBitForBitAsBefore) {
  for (const auto& f : fixtures()) {
    ScenarioWarnings w;
    const Scenario s = load_scenario_file(kDir + f.dir + "/scenario.toml", {}, &w);
    RunOptions o;
    o.out_dir = tmp_dir(f.dir);
    o.quiet = true;
    run_scenario(s, o);
    EXPECT_EQ(read_file(o.out_dir + "/trajectory.csv"), read_file(kDir + f.dir + "/trajectory.csv")) << f.dir;
    if (std::string(f.dir) != "door") continue;
    EXPECT_EQ(read_file(o.out_dir + "/robots.csv"), read_file(kDir + "door/robots.csv"));
    auto summary = nlohmann::json::parse(read_file(o.out_dir + "/summary.json"));
    auto before = nlohmann::json::parse(read_file(kDir + "door/summary.json"));
    for (auto* j : {&summary, &before}) {
      j->erase("wall_s");
      j->erase("real_time_factor");
    }
    EXPECT_EQ(summary, before);
    // The folder it writes is in the current keys and reads back without a warning.
    ScenarioWarnings again;
    EXPECT_EQ(to_toml(load_scenario_file(o.out_dir + "/scenario.toml", {}, &again)), to_toml(s));
    EXPECT_TRUE(again.empty()) << again.front().text();
  }
}

TEST(FlatKeys, WarningTextOfAnOldDoorFolder) {
  ScenarioWarnings w;
  load_scenario_file(kDir + "door/scenario.toml", {}, &w);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].text(), kDir + "door/scenario.toml:74: field 'controller.C': an old key, read as controller.torque.C");
  EXPECT_EQ(w[1].text(),
            kDir + "door/scenario.toml:75: field 'controller.torque_law': an old key, read as controller.torque.law");
  // The 38 old keys of other controller types, the corner of the by-target rule and the kilobot
  // motion model (force mode) in one line.
  EXPECT_EQ(w[2].text(), kDir +
                             "door/scenario.toml: 46 settings not read by this scenario (controller.type = \"torque\", "
                             "physics.input = \"force\"), ignored: controller.goal_x_m, controller.goal_y_m, "
                             "controller.orientation_law, controller.k_orient_m_per_rad, controller.orient_clamp_m, "
                             "controller.fixed_point_along_m and 40 more; `globalswarm scenarios --show " +
                             kDir + "door/scenario.toml` prints it with the current keys");
}

TEST(FlatKeys, SetOverridesWithOldKeys) {
  ScenarioWarnings w;
  Scenario s = load_scenario("door", {"controller.C=1.0", "controller.torque_law=original"}, &w);
  EXPECT_EQ(s.controller.torque.C, 1.0);
  EXPECT_EQ(s.controller.torque.law, TorqueLaw::original);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].text(), "--set controller.C=1.0: field 'controller.C': an old key, read as controller.torque.C");
  EXPECT_EQ(w[1].text(),
            "--set controller.torque_law=original: field 'controller.torque_law': an old key, read as "
            "controller.torque.law");
  // A shared setting goes into every table that has it.
  w.clear();
  s = load_scenario("translation", {"controller.k_tau_m_per_rad=5"}, &w);
  EXPECT_EQ(s.controller.translation.k_tau_m_per_rad, 5.0);
  EXPECT_EQ(s.controller.pose.k_tau_m_per_rad, 5.0);
  EXPECT_EQ(s.controller.pose_naive.k_tau_m_per_rad, 5.0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].message,
            "an old key, read as controller.translation.k_tau_m_per_rad (and into controller.pose.k_tau_m_per_rad, "
            "controller.pose-naive.k_tau_m_per_rad)");
  // An old key the scenario does not read: one line, no new key to name.
  w.clear();
  s = load_scenario("door", {"controller.line_a=0.25"}, &w);
  EXPECT_EQ(s.controller.line.a, 0.25);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].text(),
            "--set controller.line_a=0.25: field 'controller.line_a': not read by this scenario (controller.type = "
            "\"torque\", physics.input = \"force\"), ignored");
}

TEST(FlatKeys, ATypeChosenLaterSeesTheOldKeysToo) {
  // The old pose folder run as Alg. 1: its goal and gains were read into [controller.pose-naive].
  ScenarioWarnings w;
  const Scenario s = load_scenario_file(kDir + "pose/scenario.toml", {"controller.type=pose-naive"}, &w);
  EXPECT_EQ(s.controller.type, ControllerType::pose_naive);
  EXPECT_EQ(s.controller.pose_naive.x_m, 40.0);
  EXPECT_EQ(s.controller.pose_naive.theta_rad, 1.0471975511965976);
  EXPECT_EQ(s.controller.pose_naive.k_tau_clamp_m, 4.0);
  EXPECT_EQ(s.controller.pose_naive.stop_radius_m, 1.0);
  ASSERT_FALSE(w.empty());
  EXPECT_NE(w[0].message.find("read as controller.pose-naive."), std::string::npos) << w[0].text();
}

TEST(FlatKeys, OldAndNewKeyInOneFileAreRefused) {
  try {
    load_scenario_text("[controller]\nC = 0.5\n[controller.torque]\nC = 0.7\n", "both.toml");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "both.toml:4: field 'controller.torque.C': also set by the old key controller.C (line 2); keep one "
                 "of them");
  }
  // An old key in the file and the new one in --set: the override wins, as for any key.
  ScenarioWarnings w;
  EXPECT_EQ(
      load_scenario_text("[controller]\nC = 0.5\n", "old.toml", {"controller.torque.C=0.7"}, &w).controller.torque.C,
      0.7);
}

TEST(FlatKeys, ErrorsNameTheOldKeyAsWritten) {
  auto error_of = [](const std::string& text) {
    try {
      ScenarioWarnings w;
      load_scenario_text(text, "old.toml", {}, &w);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("[controller]\nC = 3\n"), "old.toml:2: field 'controller.C': 3.0 is out of range [0, 2]");
  EXPECT_EQ(error_of("[controller]\n\ntorque_law = \"sideways\"\n"),
            "old.toml:3: field 'controller.torque_law': unknown value \"sideways\"; expected one of \"paper\", "
            "\"original\"");
  EXPECT_EQ(error_of("[controller]\ntargets_rad = []\n"),
            "old.toml:2: field 'controller.targets_rad': needs at least one target");
  EXPECT_EQ(error_of("[controller]\nline_a = 0\nline_b = 0\n"),
            "old.toml:2: field 'controller.line_a': a and b cannot both be 0");
}

TEST(FlatKeys, OldSweepDirectoryIsTheSameSweep) {
  // The sweep folder fixture's base_scenario.toml is in the flat keys, and its journal's
  // fingerprint is over that text (core/sweep tests --resume on it).
  const std::string stored = read_file("core/sweep/testdata/flat_keys_sweep/dir/base_scenario.toml");
  ScenarioWarnings w;
  const Scenario s = load_scenario_text(stored, "base_scenario.toml", {}, &w);
  EXPECT_EQ(to_toml(s), to_toml(load_scenario("door", {"run.duration_s=0.2"})));
}

}  // namespace
}  // namespace gs
