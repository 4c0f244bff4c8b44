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
  Scenario s = load_scenario("door", {"controller.torque.C=1.0", "robots.count=120", "controller.torque.law=original"});
  EXPECT_DOUBLE_EQ(s.controller.torque.C, 1.0);
  EXPECT_EQ(s.robots.count, 120);
  EXPECT_EQ(s.controller.torque.law, TorqueLaw::original);
  expect_error("", {"--set controller.torque.Cx=1", "controller.torque.Cx", "unknown key"}, {"controller.torque.Cx=1"});
  expect_error("",
               {"--set controller.torque.law=sideways", "controller.torque.law", "unknown value \"sideways\"",
                "\"paper\", \"original\""},
               {"controller.torque.law=sideways"});
  expect_error("", {"--set robots.count=x"}, {"robots.count=x"});
  expect_error("", {"expected KEY=VALUE"}, {"robots.count"});
}

TEST(Scenario, ResolvedTomlRoundTripsBitForBit) {
  for (const auto& b : builtin_scenarios()) {
    ScenarioWarnings w;
    Scenario s = load_scenario(b.name, {}, &w);
    EXPECT_TRUE(w.empty()) << b.name << ": " << w.front().text();  // the built-ins are in the current keys
    std::string t = to_toml(s);
    ScenarioWarnings again;
    Scenario r = load_scenario_text(t, "resolved.toml", {}, &again);
    EXPECT_EQ(to_toml(r), t) << b.name;
    EXPECT_TRUE(again.empty()) << b.name << ": " << again.front().text();
    EXPECT_EQ(r.object.theta_rad, s.object.theta_rad) << b.name;
    EXPECT_EQ(r.workspace.width_m, s.workspace.width_m) << b.name;
    // Every key: every table, read back exactly.
    const std::string all = to_toml(s, TomlKeys::all);
    ScenarioWarnings unread;
    EXPECT_EQ(to_toml(load_scenario_text(all, "all.toml", {}, &unread), TomlKeys::all), all) << b.name;
  }
}

TEST(Scenario, EveryControllerTypeRoundTripsAndWarnsNothing) {
  // Each type with its law variants, from a file that sets values in every table.
  const std::string tables =
      "[controller.mean]\ngoal_x_m = 3.5\n[controller.torque]\nC = 0.75\nlaw = \"original\"\n"
      "[controller.orientation]\nlaw = \"fixed-point\"\nfixed_point_along_m = 5.5\ntargets_rad = [1.2, 1.9]\n"
      "park_when_reached = true\npark_y_m = 18.5\n[controller.translation]\npush_dir_rad = 0.25\n"
      "[controller.line]\nlaw = \"original\"\nclamp_m = 5.0\n[controller.pose]\nC_m = 0.75\nstop_radius_m = 1.5\n"
      "T_theta_rad = 0.1\n[controller.pose-naive]\nT_x_m = 0.5\n";
  for (const char* type : {"mean", "torque", "orientation", "translation", "line", "pose", "pose-naive"}) {
    ScenarioWarnings w;
    const Scenario s = load_scenario_text(tables, "tables.toml", {std::string("controller.type=") + type}, &w);
    ASSERT_EQ(w.size(), 1u) << type;  // the other types' tables, in one line
    EXPECT_NE(w[0].message.find("not read by this scenario"), std::string::npos) << w[0].text();
    const std::string t = to_toml(s);
    EXPECT_NE(t.find(std::string("[controller.") + type + "]"), std::string::npos) << type;
    ScenarioWarnings again;
    const Scenario r = load_scenario_text(t, "resolved.toml", {}, &again);
    EXPECT_EQ(to_toml(r), t) << type;
    EXPECT_TRUE(again.empty()) << type << ": " << again.front().text();
  }
  const Scenario s = load_scenario_text(tables, "tables.toml", {"controller.type=orientation"}, nullptr);
  EXPECT_EQ(s.controller.orientation.law, OrientationLaw::fixed_point);
  EXPECT_EQ(s.controller.orientation.targets_rad, (std::vector<double>{1.2, 1.9}));
  EXPECT_EQ(s.controller.torque.law, TorqueLaw::original);  // read, though not this type's
  EXPECT_EQ(s.controller.line.law, LineLaw::original);
  EXPECT_EQ(s.controller.pose.C_m, 0.75);
  EXPECT_EQ(s.controller.pose_naive.T_x_m, 0.5);
}

TEST(Scenario, ResolvedTomlHoldsOnlyWhatTheScenarioReads) {
  auto shown = [](const char* name) { return to_toml(load_scenario(name)); };
  const std::string door = shown("door");
  EXPECT_NE(door.find("[controller.torque]  # eq. (5): push a hinged door at C L from its pivot\nC = 0.625"),
            std::string::npos)
      << door;
  for (const char* absent : {"[controller.line]", "[controller.pose]", "[controller.mean]", "targets_rad",
                             "corner_alt_x_m", "speed_mps", "program_masks", "share_period_s"})
    EXPECT_EQ(door.find(absent), std::string::npos) << absent;
  EXPECT_NE(door.find("light_choice"), std::string::npos);  // the rig's choice of lights (validate)
  EXPECT_NE(door.find("brownian_force_N"), std::string::npos);
  const std::string kilobot = shown("kilobot");  // lights mode, hysteresis off
  EXPECT_EQ(kilobot.find("brownian_force_N"), std::string::npos);
  EXPECT_EQ(kilobot.find("[noise]"), std::string::npos);
  EXPECT_NE(kilobot.find("speed_mps"), std::string::npos);
  EXPECT_NE(kilobot.find("regather in a corner\nenabled = false\n\n"), std::string::npos) << kilobot;
  const std::string pose = shown("pose");  // Alg. 2 regathers behind the push: no fixed corner
  EXPECT_EQ(pose.find("corner_x_m"), std::string::npos);
  EXPECT_NE(pose.find("T_theta_rad"), std::string::npos);
  EXPECT_EQ(shown("orientation").find("fixed_point_along_m"), std::string::npos);  // eq. (6)
  EXPECT_NE(shown("line").find("approach_tol_m"), std::string::npos);              // the original law
  EXPECT_EQ(load_scenario_text("[controller]\ntype = \"line\"\n", "t.toml").controller.line.law, LineLaw::paper);
  EXPECT_EQ(to_toml(load_scenario_text("[controller]\ntype = \"line\"\n", "t.toml")).find("approach_tol_m"),
            std::string::npos);
  // No flat key of the old form is written.
  for (const auto& b : builtin_scenarios())
    for (const char* old : {"\nC = ", "\ntorque_law", "\nline_a", "\npose_x_m", "\nalg2_C_m", "\ngoal_theta_rad"}) {
      const std::string t = to_toml(load_scenario(b.name));
      const auto at = t.find(old);
      if (at == std::string::npos) continue;
      EXPECT_NE(t.rfind("[controller.", at), std::string::npos) << b.name << old;  // only inside a typed table
      EXPECT_GT(t.rfind("[controller.", at), t.rfind("[controller]", at)) << b.name << old;
    }
}

TEST(Scenario, SettingsTheScenarioDoesNotReadAreWarned) {
  auto warnings = [](const std::string& text, const std::vector<std::string>& sets = {}) {
    ScenarioWarnings w;
    load_scenario_text(text, "t.toml", sets, &w);
    std::vector<std::string> out;
    for (const auto& x : w) out.push_back(x.text());
    return out;
  };
  // Another type's table.
  EXPECT_EQ(warnings("[controller]\ntype = \"torque\"\n[controller.line]\na = 1.0\nb = 0.0\n"),
            std::vector<std::string>{"t.toml: 2 settings not read by this scenario (controller.type = \"torque\", "
                                     "physics.input = \"force\"), ignored: controller.line.a, controller.line.b"});
  // Brownian noise in lights mode (the kilobot model's noise is kilobot.heading_noise_rad).
  EXPECT_EQ(warnings("[physics]\ninput = \"lights\"\n[noise]\nbrownian_force_N = 5.0\n"),
            std::vector<std::string>{"t.toml:4: field 'noise.brownian_force_N': not read by this scenario "
                                     "(controller.type = \"torque\", physics.input = \"lights\"), ignored"});
  // The kilobot motion model in force mode; its choice of lights is read (validate drives the rig).
  EXPECT_EQ(warnings("[kilobot]\nspeed_mps = 0.02\nlight_choice = \"share\"\nshare_period_s = 2.0\n"),
            std::vector<std::string>{"t.toml:2: field 'kilobot.speed_mps': not read by this scenario "
                                     "(controller.type = \"torque\", physics.input = \"force\"), ignored"});
  // Hysteresis settings while it is off; the alt corner without the by-target rule.
  EXPECT_EQ(warnings("[controller.hysteresis]\nenabled = false\nvar_max_m2 = 4.0\n"),
            std::vector<std::string>{"t.toml:3: field 'controller.hysteresis.var_max_m2': not read by this "
                                     "scenario (controller.type = \"torque\", physics.input = \"force\"), ignored"});
  EXPECT_EQ(warnings("[controller.hysteresis]\ncorner_alt_y_m = 4.0\n").size(), 1u);
  // "behind" needs Alg. 2's push direction.
  EXPECT_EQ(warnings("[controller.hysteresis]\ncorner_rule = \"behind\"\n"),
            std::vector<std::string>{"t.toml:2: field 'controller.hysteresis.corner_rule': \"behind\" needs the "
                                     "push direction that only the pose controller (Alg. 2) states; a \"torque\" "
                                     "controller regathers at corner_x_m, corner_y_m, as with \"fixed\""});
  // An override is its own input, with its own line.
  EXPECT_EQ(warnings("", {"controller.pose.x_m=3"}),
            std::vector<std::string>{"--set controller.pose.x_m=3: field 'controller.pose.x_m': not read by this "
                                     "scenario (controller.type = \"torque\", physics.input = \"force\"), ignored"});
  // What the scenario reads warns nothing, whichever input set it.
  EXPECT_TRUE(
      warnings("[controller]\ntype = \"pose\"\n[controller.pose]\nx_m = 3.0\n", {"controller.pose.y_m=4"}).empty());
}

TEST(Scenario, WarningsGoToStderrWithoutASink) {
  testing::internal::CaptureStderr();
  const Scenario s = load_scenario("door", {"controller.C=0.5"});
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(s.controller.torque.C, 0.5);
  EXPECT_EQ(err,
            "globalswarm: warning: --set controller.C=0.5: field 'controller.C': an old key, read as "
            "controller.torque.C\n");
}

TEST(Scenario, LawsAreCheckedWhenTheFileLoads) {
  expect_error("[controller.orientation]\nlaw = \"eq7\"\n",
               {"bad.toml:2:", "controller.orientation.law", "unknown value \"eq7\"", "\"eq6\", \"fixed-point\""});
  expect_error("[controller.line]\nlaw = 3\n", {"bad.toml:2:", "controller.line.law", "\"paper\", \"original\""});
  EXPECT_EQ(load_scenario_text("[controller.line]\nlaw = \"original\"\n", "t.toml").controller.line.law,
            LineLaw::original);
}

TEST(Scenario, PosePrevIsRefusedWithWhatToUseInstead) {
  expect_error("[controller]\ntype = \"pose-prev\"\n", {"bad.toml:2:", "controller.type", "\"pose-prev\" was removed",
                                                        "type = \"pose\" (Alg. 2", "\"orientation\" with targets_rad"});
  expect_error("", {"--set controller.type=pose-prev", "was removed"}, {"controller.type=pose-prev"});
}

TEST(Scenario, GoalPoseOfThePoseControllersOnly) {
  Scenario s = load_scenario("pose");
  ASSERT_TRUE(goal_pose(s.controller));
  EXPECT_EQ(goal_pose(s.controller)->x_m, 40.0);
  EXPECT_EQ(goal_pose(s.controller)->theta_rad, 1.0471975511965976);
  s.controller.type = ControllerType::pose_naive;
  s.controller.pose_naive.y_m = 7.0;
  EXPECT_EQ(goal_pose(s.controller)->y_m, 7.0);
  for (auto t : {ControllerType::mean, ControllerType::torque, ControllerType::orientation, ControllerType::translation,
                 ControllerType::line}) {
    s.controller.type = t;
    EXPECT_FALSE(goal_pose(s.controller)) << to_string(t);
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
