// SPDX-License-Identifier: MIT
#include "hardware/light_program.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace gs::hardware {
namespace {

std::string error_of(const std::string& text, int repeat = 0) {
  try {
    parse_light_program(text, repeat);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LightProgram, ParsesNamesJoinedLightsAndMasks) {
  const auto p = parse_light_program("E:10  N+NE:5 0x05:2.5 off:1 16:0.5", 2);
  ASSERT_EQ(p.steps.size(), 5u);
  EXPECT_EQ(p.steps[0].mask, 4u);
  EXPECT_EQ(p.steps[0].duration_s, 10.0);
  EXPECT_EQ(p.steps[1].mask, 3u);
  EXPECT_EQ(p.steps[2].mask, 5u);
  EXPECT_EQ(p.steps[2].duration_s, 2.5);
  EXPECT_EQ(p.steps[3].mask, 0u);
  EXPECT_EQ(p.steps[4].mask, 16u);
  EXPECT_DOUBLE_EQ(p.period_s(), 19.0);
  EXPECT_DOUBLE_EQ(p.length_s(), 38.0);
}

TEST(LightProgram, MaskAtSwitchesAtBoundariesRepeatsAndEnds) {
  const auto p = parse_light_program("E:10 N:5 W:5 S:5", 2);
  EXPECT_EQ(p.mask_at(0), 4u);
  EXPECT_EQ(p.mask_at(9.9), 4u);
  EXPECT_EQ(p.mask_at(10.0 - 1e-9), 1u);  // a frame time that rounds down still switches
  EXPECT_EQ(p.mask_at(14.9), 1u);
  EXPECT_EQ(p.mask_at(15.0), 64u);
  EXPECT_EQ(p.mask_at(20.0), 16u);
  EXPECT_EQ(p.mask_at(25.0), 4u);  // second pass
  EXPECT_EQ(p.mask_at(49.9), 16u);
  EXPECT_EQ(p.mask_at(50.0), 0u);  // ended
  const auto forever = parse_light_program("N:1 S:1");
  EXPECT_TRUE(std::isinf(forever.length_s()));
  EXPECT_EQ(forever.mask_at(1001.5), 16u);
}

TEST(LightProgram, MalformedProgramsNameTheStepAndTheField) {
  EXPECT_NE(error_of("E:10 Q:5").find("step 2 'Q:5': lights"), std::string::npos) << error_of("E:10 Q:5");
  EXPECT_NE(error_of("E:10 N:-5").find("step 2 'N:-5': seconds"), std::string::npos);
  EXPECT_NE(error_of("E:10 N:5s").find("seconds: '5s'"), std::string::npos);
  EXPECT_NE(error_of("E10").find("step 1 'E10': expected LIGHTS:SECONDS"), std::string::npos);
  EXPECT_NE(error_of("E: 10").find("step 1 'E:'"), std::string::npos);
  EXPECT_NE(error_of("0x1ff:5").find("step 1 '0x1ff:5': lights"), std::string::npos);
  EXPECT_NE(error_of("N++E:5").find("empty light name"), std::string::npos);
  EXPECT_NE(error_of("N:0").find("not a positive number"), std::string::npos);
  EXPECT_NE(error_of("N:nan").find("not a positive number"), std::string::npos);
  EXPECT_NE(error_of("   ").find("no steps"), std::string::npos);
  EXPECT_NE(error_of("N:5", -1).find("--repeat"), std::string::npos);
}

TEST(LightProgram, ScenarioProgramMasks) {
  KilobotDef kb;
  kb.program_masks = {1, 4};
  kb.program_period_s = 2.5;
  const auto p = scenario_light_program(kb);
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.mask_at(2.4), 1u);
  EXPECT_EQ(p.mask_at(2.5), 4u);
  EXPECT_EQ(p.mask_at(5.0), 1u);
  EXPECT_TRUE(scenario_light_program(KilobotDef{}).empty());
}

}  // namespace
}  // namespace gs::hardware
