// SPDX-License-Identifier: MIT
// Frame goldens (labels gl, golden): one 640x360 frame of each built-in scenario at the start
// (step 0), just after the first contact (kilobot, without an object: a middle step) and late
// (steps in golden_scenarios.cpp), rendered from
// the live run through build_scene() as `globalswarm run SCENARIO --frames` does, and compared
// with tests/golden/frames/<scenario>_{start,contact,late}.png by check_golden (tier 1: equal
// pixels; tier 2: the manifest's max_delta / max_fraction, defaults 2 and 0.1%).
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>

#include "core/scenario.h"
#include "render/image/golden.h"
#include "tests/gl_test_main.h"
#include "tests/golden_scenarios.h"
#include "tests/scene_capture.h"

namespace gs::tests {
namespace {

constexpr int kWidth = 640, kHeight = 360;

class FrameGolden : public ::testing::TestWithParam<GoldenScenario> {};

TEST_P(FrameGolden, StartContactLate) {
  const GoldenScenario g = GetParam();
  const Scenario s = load_scenario(g.name);
  const auto scenes = capture_scenes(s, {0, g.contact_step, g.late_step});
  ASSERT_EQ(scenes.size(), 3u);
  // The steps mean what their names say.
  EXPECT_EQ(scenes[0].n_contact, 0) << g.name << ": robots touch the object at the start";
  if (g.has_object) {
    EXPECT_GT(scenes[1].n_contact, 0) << g.name << ": no contact at step " << g.contact_step
                                      << ": move contact_step in tests/golden_scenarios.cpp";
  }
  render::ViewSettings view;
  view.width_px = kWidth;
  view.height_px = kHeight;
  const char* which[] = {"start", g.has_object ? "contact" : "mid", "late"};
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const render::Image frame = test_renderer().render(scenes[i].scene, view);
    ASSERT_EQ(frame.width, kWidth);
    ASSERT_EQ(frame.height, kHeight);
    render::GoldenOptions o;
    o.suite = "frames";
    o.command = fmt::format("globalswarm run {} --frames (live build_scene), step {} (t = {:.3f} s, mode {}), {}x{}",
                            g.name, scenes[i].step, scenes[i].t_s, scenes[i].mode, kWidth, kHeight);
    o.renderer = renderer_string();
    const auto r = render::check_golden(fmt::format("{}_{}", g.name, which[i]), frame, o);
    EXPECT_TRUE(r.passed) << r.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, FrameGolden, ::testing::ValuesIn(golden_scenarios()), [](const auto& info) {
  std::string n = info.param.name;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

}  // namespace
}  // namespace gs::tests
