// SPDX-License-Identifier: MIT
#include "core/scenario.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace gs {
namespace {

// Expects load_scenario_text(text) to fail with a message containing every fragment.
void expect_error(const std::string& text, std::initializer_list<const char*> fragments,
                  const std::vector<std::string>& sets = {}) {
  try {
    load_scenario_text(text, "bad.toml", sets);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const Error& e) {
    for (const char* f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

TEST(Scenario, DefaultsAndUnitsFromText) {
  Scenario s = load_scenario_text("[robots]\ncount = 12\nradius_m = 0.1\n[controller]\ntype = \"mean\"\n", "t.toml");
  EXPECT_EQ(s.robots.count, 12);
  EXPECT_DOUBLE_EQ(s.robots.radius_m, 0.1);
  EXPECT_EQ(s.controller.type, ControllerType::mean);
  EXPECT_DOUBLE_EQ(s.controller.kp_N_per_m, 12.0);  // default
}

TEST(Scenario, ErrorsNameFileLineAndKey) {
  expect_error("[robots]\ncount = 12\ncolour = \"red\"\n", {"bad.toml:3:", "robots.colour", "unknown key"});
  expect_error("[robot]\ncount = 12\n", {"bad.toml:1:", "robot", "unknown key"});
  expect_error("[robots]\n\ncount = \"many\"\n", {"bad.toml:3:", "robots.count", "expected an integer"});
  expect_error("[physics]\ndt_s = 0.5\n", {"bad.toml:2:", "physics.dt_s", "out of range"});
  expect_error("[robots]\nradius_m = 0.001\n", {"bad.toml:2:", "robots.radius_m", "out of range"});
  expect_error("[robots]\ncount = 0\n", {"robots.count", "out of range"});
  expect_error("[robots]\ncount = 10000000\n", {"robots.count", "out of range"});
  expect_error("[object]\nlength_m = nan\n", {"bad.toml:2:", "object.length_m", "finite"});
  expect_error("[object]\nlength_m = -3.0\n", {"object.length_m", "out of range"});
  expect_error("[controller]\ntype = \"spin\"\n", {"bad.toml:2:", "controller.type", "unknown value \"spin\""});
  expect_error("[controller]\ntype = \n", {"bad.toml:2:"});  // TOML syntax error
  expect_error("[robots]\ngrid_pitch_m = 0.2\n", {"robots.grid_pitch_m", "solver"});
  expect_error("robots = 3\n", {"bad.toml:1:", "expected a table"});
}

TEST(Scenario, SetOverridesAreCheckedLikeTheFile) {
  Scenario s =
      load_scenario("door", {"controller.torque.C=1.0", "robots.count=120", "controller.torque.law=original"});
  EXPECT_DOUBLE_EQ(s.controller.torque.C, 1.0);
  EXPECT_EQ(s.robots.count, 120);
  EXPECT_EQ(s.controller.torque.law, TorqueLaw::original);
  expect_error("", {"--set controller.torque.Cx=1", "controller.torque.Cx", "unknown key"},
               {"controller.torque.Cx=1"});
  expect_error("", {"--set controller.torque.law=sideways", "controller.torque.law", "unknown value \"sideways\"",
                    "\"paper\", \"original\""},
               {"controller.torque.law=sideways"});
  expect_error("", {"--set robots.count=x"}, {"robots.count=x"});
  expect_error("", {"expected KEY=VALUE"}, {"robots.count"});
}

TEST(Scenario, ResolvedTomlRoundTripsBitForBit) {
  for (const auto& b : builtin_scenarios()) {
    Scenario s = load_scenario(b.name);
    std::string t = to_toml(s);
    Scenario r = load_scenario_text(t, "resolved.toml");
    EXPECT_EQ(to_toml(r), t) << b.name;
    EXPECT_EQ(r.object.theta_rad, s.object.theta_rad) << b.name;
    EXPECT_EQ(r.workspace.width_m, s.workspace.width_m) << b.name;
  }
}

TEST(Scenario, BuiltinsCoverEveryTaskOfThePaper) {
  std::vector<std::string> names;
  for (const auto& b : builtin_scenarios()) names.push_back(b.name);
  for (const char* n : {"door", "orientation", "translation", "line", "pose-naive", "pose"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  EXPECT_THROW(load_scenario("no-such-task"), Error);
}

}  // namespace
}  // namespace gs
