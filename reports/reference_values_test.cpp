// SPDX-License-Identifier: MIT
// The reference values (reports/reference_values.toml): the embedded file parses to the numbers
// the claims use, every bad edit is an error naming the file, line and key, and the claim runs
// follow the file.
#include "reports/reference_values.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "core/error.h"
#include "reports/claims.h"

namespace gs::reports {
namespace {

const std::string kText = reference_values_toml();

/// The 1-based line of the first occurrence of `what` in `text`.
long line_of(const std::string& text, const std::string& what) {
  const std::size_t p = text.find(what);
  if (p == std::string::npos) return -1;
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(p), '\n'));
}

/// The embedded text with `from` (which must occur) replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  const std::size_t p = kText.find(from);
  if (p == std::string::npos) throw std::runtime_error("the reference values no longer hold: " + from);
  std::string t = kText;
  t.replace(p, from.size(), to);
  return t;
}

std::string error_of(const std::string& text) {
  try {
    parse_reference_values(text, "ref.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ReferenceValues, TheEmbeddedFileHoldsThePapersAndTheOriginalsNumbers) {
  const ReferenceValues& v = reference_values();
  // The paper's four pushing points of Fig. 2 and the original's 7L/12, and the fastest ones.
  ASSERT_EQ(v.door.pushing_points.size(), 5u);
  EXPECT_EQ(v.door.pushing_points[1].label, "7L/12");
  EXPECT_EQ(v.door.pushing_points[2].c, 0.625);
  EXPECT_EQ(v.door.pushing_points[2].label, "5L/8");
  EXPECT_EQ(v.fastest_turning.fastest_c, 0.625);
  EXPECT_EQ(v.fastest_turning.among_c, (std::vector<double>{0.5, 0.625, 0.75, 1.0}));
  EXPECT_EQ(v.original_fastest.fastest_c, 0.5);
  EXPECT_EQ(v.original_fastest.among_c.size(), 5u);
  // The statistics: 30 seeds (5 quick), 95 % intervals, a seeded bootstrap.
  EXPECT_EQ(v.statistics.seeds, 30);
  EXPECT_EQ(v.statistics.quick_seeds, 5);
  EXPECT_EQ(v.statistics.level, 0.95);
  EXPECT_EQ(v.statistics.bootstrap_seed, 2016u);
  EXPECT_EQ(v.door.sweep_c.front(), 0.3);
  EXPECT_EQ(v.door.sweep_c.back(), 1.0);
  EXPECT_EQ(v.door.rate_from_s, 1.5);
  EXPECT_EQ(v.door.rate_to_s, 7.0);
  EXPECT_EQ(v.door.brownian_force_N, 20.0);
  EXPECT_EQ(v.translation.start_tilts_deg, (std::vector<int>{30, 15, 0, -15, -30}));
  // §V: C = L and C = L/2 on the rig, 150 s each; L/2 turns the door further.
  ASSERT_EQ(v.rig_door.pushing_points.size(), 2u);
  EXPECT_EQ(v.rig_door.duration_s, 150.0);
  EXPECT_EQ(v.rig_half_turns_door.further_c, 0.5);
  EXPECT_EQ(v.rig_half_turns_door.than_c, 1.0);
  EXPECT_EQ(v.dtheta_converges.final_abs_dtheta_deg, 4.0);
  // The original's door angles: 5 pushing points at 5 s and 10 s; C = L/2 at 5 s is 41.9° [39.4, 55.9].
  ASSERT_EQ(v.door_angle.values.size(), 10u);
  EXPECT_EQ(v.door_angle.values[0].c, 0.5);
  EXPECT_EQ(v.door_angle.values[0].t_s, 5.0);
  EXPECT_EQ(v.door_angle.values[0].median_deg, 41.9);
  EXPECT_EQ(v.door_angle.values[0].min_deg, 39.4);
  EXPECT_EQ(v.door_angle.values[0].max_deg, 55.9);
  ASSERT_EQ(v.translation_x.values.size(), 5u);
  EXPECT_EQ(v.translation_x.values[3].tilt_deg, -15);
  EXPECT_EQ(v.translation_x.values[3].x_m, 28.18);
  EXPECT_EQ(v.translation_x.min_m, 28.18);
  EXPECT_EQ(v.translation_x.max_m, 30.31);
  EXPECT_EQ(v.orientation_first_target.original_step, 144);
  EXPECT_EQ(v.orientation_first_target.min_step, 91);
  EXPECT_EQ(v.orientation_first_target.steps_per_s, 60.0);
  ASSERT_EQ(v.line_x.values.size(), 3u);
  EXPECT_EQ(v.line_x.values[2].t_s, 60.0);
  EXPECT_EQ(v.line_x.values[2].rerun_x_m, 36.93);
  EXPECT_EQ(v.line_x.values[2].log_x_m, 38.52);
}

TEST(ReferenceValues, EveryClaimAndComparisonStatesItsSource) {
  const ReferenceValues& v = reference_values();
  for (const ClaimText* c :
       {&v.fastest_turning.text, &v.end_loses_robots.text, &v.dtheta_converges.text, &v.line_reached, &v.pose_reached,
        &v.perpendicular_splits_less, &v.rig_half_turns_door.text}) {
    EXPECT_EQ(c->section.rfind("§", 0), 0u) << "a claim's section is the paper's: " << c->section;
    EXPECT_FALSE(c->claim.empty());
  }
  for (const OriginalSource* s :
       {&v.door_angle.source, &v.translation_x.source, &v.orientation_first_target.source, &v.line_x.source}) {
    EXPECT_EQ(s->source.rfind("the original simulations", 0), 0u) << s->source;
    EXPECT_FALSE(s->band.empty());
  }
  // No number is sourced to a document outside the repository.
  for (const std::string& outside :
       {"reference " + std::string("§"), "../" + std::string("shared"), "notes " + std::string("§")})
    EXPECT_EQ(kText.find(outside), std::string::npos) << outside;
}

TEST(ReferenceValues, BadEditsNameTheFileLineAndKey) {
  struct Case {
    std::string from, to;  // the edit
    std::string at;        // text on the line the error names, in the edited file
    std::string key, message;
  };
  const std::vector<Case> cases = {
      {"rate_to_s = 7.0", "rate_to_s = 7.0\ncolour = 1", "colour = 1", "door.colour", "unknown key"},
      {"brownian_force_N = 20.0", "brownian_force_N = \"20\"", "brownian_force_N = \"20\"", "door.brownian_force_N",
       "must be a number"},
      {"rate_from_s = 1.5", "rate_from_s = 8.0", "rate_to_s = 7.0", "door.rate_to_s", "greater than rate_from_s"},
      {"{ c = 1.0, label = \"L\" },\n]", "{ c = 1.5, label = \"L\" },\n]", "c = 1.5", "door.pushing_points[5].c",
       "is not in [0, 1]"},
      {"{ c = 1.0, label = \"L\" },\n]", "{ c = 0.9, label = \"L/2\" },\n]", "c = 0.9", "door.pushing_points[5].label",
       "'L/2' is given twice"},
      {"start_tilts_deg = [30, 15,", "start_tilts_deg = [30.0, 15,", "start_tilts_deg", "translation.start_tilts_deg",
       "must be integers"},
      {"duration_s = 150.0", "duration_s = 0.0", "duration_s = 0.0", "rig_door.duration_s", "must be positive"},
      {"fastest_c = 0.625", "fastest_c = 0.6", "fastest_c = 0.6", "claim.fastest_turning.fastest_c",
       "C = 0.6 is not one of door.pushing_points"},
      {"compare_c = 0.625", "compare_c = 1.0", "compare_c = 1.0", "claim.end_loses_robots.compare_c", "must differ"},
      {"further_c = 0.5", "further_c = 0.625", "further_c = 0.625", "claim.rig_half_turns_door.further_c",
       "not one of rig_door.pushing_points"},
      {"claim = \"Line following brings the object onto the line, its long axis perpendicular to it.\"", "claim = \"\"",
       "claim = \"\"", "claim.line_reached.claim", "must not be empty"},
      {"section = \"§IV.e, Fig. 7\"\n", "", "[claim.perpendicular_splits_less]",
       "claim.perpendicular_splits_less.section", "is required"},
      {"median_deg = 41.9, min_deg = 39.4", "median_deg = 38.0, min_deg = 39.4", "median_deg = 38.0",
       "original.door_angle.values[1].median_deg", "outside its band [39.4, 55.9]"},
      {"{ c = 1.0, t_s = 10.0,", "{ c = 0.8, t_s = 10.0,", "c = 0.8", "original.door_angle.values[10].c",
       "not one of door.pushing_points"},
      {"{ tilt_deg = 15, x_m = 29.49 }", "{ tilt_deg = 45, x_m = 29.49 }", "tilt_deg = 45",
       "original.translation_x.values[2].tilt_deg", "45° is not one of translation.start_tilts_deg"},
      {"seeds = 30", "seeds = 1", "seeds = 1", "statistics.seeds", "is not in [2, 100000]"},
      {"sweep_c = [0.3, 0.35,", "sweep_c = [0.35, 0.3,", "sweep_c = [0.35", "door.sweep_c", "strictly increasing"},
      {"among_c = [0.5, 0.625, 0.75, 1.0]", "among_c = [0.5, 0.75, 1.0]", "among_c = [0.5, 0.75",
       "claim.fastest_turning.among_c", "must hold fastest_c"},
      {"among_c = [0.5, 0.625, 0.75, 1.0]", "among_c = [0.5, 0.625, 0.7]", "among_c = [0.5, 0.625, 0.7]",
       "claim.fastest_turning.among_c", "C = 0.7 is not one of door.pushing_points"},
      {"pose_s = 600.0", "pose_s = -1.0", "pose_s = -1.0", "tasks.pose_s", "is not in [1, "},
      {"{ tilt_deg = 15, x_m = 29.49 }", "{ tilt_deg = 15, x_m = 31.0 }", "x_m = 31.0",
       "original.translation_x.values[2].x_m", "outside its band [28.18, 30.31]"},
      {"min_step = 91", "min_step = 150", "min_step = 150", "original.orientation_first_target.min_step",
       "the band [150, 144] is empty"},
      {"source = \"the original simulations (Fig. 5's page)", "sauce = \"the original simulations (Fig. 5's page)",
       "sauce", "original.line_x.sauce", "unknown key"},
      {"{ t_s = 40.0, rerun_x_m = 26.58", "{ t_s = 40.0, rerun_x_m = \"26.58\"", "rerun_x_m = \"26.58\"",
       "original.line_x.values[2].rerun_x_m", "must be a number"},
      {"[original.line_x]", "[original.line_y]", "[original.line_y]", "original.line_y", "unknown key"},
  };
  for (const Case& c : cases) {
    const std::string text = edited(c.from, c.to);
    const std::string e = error_of(text);
    const long line = line_of(text, c.at);
    ASSERT_GT(line, 0) << c.at;
    EXPECT_NE(e.find("ref.toml:"), std::string::npos) << e;
    EXPECT_NE(e.find("field '" + c.key + "'"), std::string::npos) << c.to << "\n -> " << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.to << "\n -> " << e;
    EXPECT_NE(e.find("ref.toml:" + std::to_string(line) + ":"), std::string::npos)
        << c.to << "\n -> " << e << " (expected line " << line << ")";
  }
}

TEST(ReferenceValues, ASyntaxErrorNamesTheLine) {
  const std::string text = edited("steps_per_s = 60", "steps_per_s = = 60");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("ref.toml:" + std::to_string(line_of(text, "steps_per_s = = 60")) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("steps_per_s"), std::string::npos) << e;
}

TEST(ReferenceValues, AMissingTableIsNamed) {
  const std::size_t a = kText.find("[original.orientation_first_target]"), b = kText.find("[original.line_x]");
  ASSERT_TRUE(a != std::string::npos && b != std::string::npos && a < b);
  const std::string text = kText.substr(0, a) + kText.substr(b);
  const std::string e = error_of(text);
  EXPECT_NE(e.find("field 'original.orientation_first_target'"), std::string::npos) << e;
  EXPECT_NE(e.find("is required"), std::string::npos) << e;
}

TEST(ReferenceValues, TheClaimRunsFollowTheFile) {
  const ReferenceValues& v = reference_values();
  ClaimOptions quick;
  quick.quick = true;
  std::set<std::string> names;
  double door_s = 0, rig_s = 0;
  for (const ClaimRun& r : claim_runs(quick)) {
    names.insert(r.name);
    if (r.name == "door_c0.625") door_s = r.scenario.run.duration_s;
    if (r.name == "rig_door_c0.5_s1") rig_s = r.scenario.run.duration_s;
    if (r.name == "door_noise_c1_s2") {
      EXPECT_EQ(r.scenario.run.duration_s, v.door.rate_to_s);
      EXPECT_EQ(r.scenario.noise.brownian_force_N, v.door.brownian_force_N);
    }
  }
  for (const char* n : {"door_noise_c0.5_s1",
                        "door_noise_c0.625_s2",
                        "door_noise_c0.75_s1",
                        "door_noise_c1_s5",
                        "door_noise_c0.5833333333333334_s5",
                        "door_noise_c0.3_s5",
                        "door_c0.5",
                        "door_c0.5833333333333334",
                        "door_c0.625",
                        "door_c0.75",
                        "door_c1",
                        "translation_p30",
                        "translation_p15",
                        "translation_z0",
                        "translation_n15",
                        "translation_n30",
                        "translation_noise_p30_s1",
                        "translation_noise_p30_s6",
                        "translation_noise_n30_s10",
                        "rig_door_c1_s1",
                        "rig_door_c0.5_s5",
                        "orientation",
                        "line",
                        "pose-naive",
                        "pose",
                        "line_noise_s5",
                        "pose_noise_s5",
                        "pose_naive_noise_s5"})
    EXPECT_TRUE(names.count(n)) << n;
  // quick: 5 seeds per claim, none more
  EXPECT_FALSE(names.count("door_noise_c1_s6"));
  EXPECT_FALSE(names.count("pose_noise_s6"));
  EXPECT_FALSE(names.count("door_noise_c0.35_s1")) << "0.35 is in the full sweep only";
  EXPECT_EQ(door_s, 10.0) << "the noise-free door runs last until the last door angle compared (10 s)";
  EXPECT_EQ(rig_s, v.rig_door.quick_duration_s);
  // The full report: 30 seeds per point of the whole sweep; --seeds sets the count.
  ClaimOptions full, seven;
  seven.seeds = 7;
  std::set<std::string> all, some;
  for (const ClaimRun& r : claim_runs(full)) all.insert(r.name);
  for (const ClaimRun& r : claim_runs(seven)) some.insert(r.name);
  EXPECT_TRUE(all.count("door_noise_c0.35_s30") && all.count("pose_noise_s30") && all.count("rig_door_c1_s30"));
  EXPECT_FALSE(all.count("pose_noise_s31"));
  EXPECT_TRUE(some.count("line_noise_s7") && !some.count("line_noise_s8"));
  ClaimOptions one;
  one.seeds = 1;
  EXPECT_THROW(claim_runs(one), Error);
}

}  // namespace
}  // namespace gs::reports
