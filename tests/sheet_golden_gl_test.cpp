// SPDX-License-Identifier: MIT
// Contact-sheet goldens (labels gl, golden): the sheets of Figs. 6, 7 and 9 at a small size
// (320x180 tiles), from live runs through build_scene() and compose_sheet() as
// `globalswarm render RUN --sheet t1,t2,...` makes them (tiles without the text band, each
// labelled with its time). Baselines: tests/golden/sheets/fig{6,7,9}.png.
// The runs are shortened (the paper's Fig. 9 spans 210 s): the sheets show the stages that the
// first tens of seconds already reach, so the test stays within a few seconds of CPU.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>

#include "core/scenario.h"
#include "render/image/golden.h"
#include "render/sheet.h"
#include "tests/gl_test_main.h"
#include "tests/scene_capture.h"

namespace gs::tests {
namespace {

constexpr int kTileWidth = 320, kTileHeight = 180;

render::ViewSettings tile_view() {
  render::ViewSettings v;
  v.width_px = kTileWidth;
  v.height_px = kTileHeight;
  v.draw_text = false;  // as the render command's sheets: each tile carries its time instead
  return v;
}

/// The tiles of one scenario at the given times, labelled "<prefix>t = 12.0 s".
std::vector<render::SheetTile> tiles(const std::string& scenario, const std::vector<double>& times_s,
                                     const std::string& prefix, std::vector<std::string>* modes = nullptr) {
  const Scenario s = load_scenario(scenario);
  std::vector<long> steps;
  for (double t : times_s) steps.push_back(step_at(s, t));
  const auto scenes = capture_scenes(s, steps);
  std::vector<render::SheetTile> out;
  for (const auto& c : scenes) {
    out.push_back({test_renderer().render(c.scene, tile_view()), fmt::format("{}t = {:.1f} s", prefix, c.t_s)});
    if (modes) modes->push_back(c.mode);
  }
  return out;
}

void check_sheet(const std::string& name, const std::vector<render::SheetTile>& t, int columns,
                 const std::string& command) {
  render::SheetOptions so;
  so.columns = columns;
  const render::Image sheet = render::compose_sheet(t, so);
  render::GoldenOptions o;
  o.suite = "sheets";
  o.command = command + fmt::format(", tiles {}x{}", kTileWidth, kTileHeight);
  o.renderer = renderer_string();
  const auto r = render::check_golden(name, sheet, o);
  EXPECT_TRUE(r.passed) << r.message;
}

// Fig. 6: line following at several times (approach, regather, following the line).
TEST(SheetGolden, Fig6LineFollowing) {
  std::vector<std::string> modes;
  const auto t = tiles("line", {0, 10, 25, 45}, "", &modes);
  // The sheet shows following: the last tile is in the follow mode.
  EXPECT_EQ(modes.back(), "follow");
  check_sheet("fig6", t, 0, "globalswarm render RUN(line) --sheet 0,10,25,45");
}

// Fig. 7: naive pushing (Alg. 1, pose-naive; top row) against perpendicular pushing (Alg. 2, pose;
// bottom row) at the same times.
TEST(SheetGolden, Fig7NaiveVersusPerpendicular) {
  auto t = tiles("pose-naive", {5, 15, 30}, "naive, ");
  const auto p = tiles("pose", {5, 15, 30}, "perpendicular, ");
  t.insert(t.end(), p.begin(), p.end());
  check_sheet("fig7", t, 3, "rows: globalswarm render RUN(pose-naive) and RUN(pose) --sheet 5,15,30 --columns 3");
}

// Fig. 9: the stages of pose control (Alg. 2, the preset's steered variant) in the preset's run:
// the start (the swarm going round to the face it pushes), phase 1 (toward P on the final line),
// a regather, phase 2 (along the final line), the trim of the axis on the goal, and done (held).
TEST(SheetGolden, Fig9PoseStages) {
  std::vector<std::string> modes;
  const auto t = tiles("pose", {0, 10, 20, 45, 170, 230}, "", &modes);
  for (const char* stage : {"approach", "regather", "follow", "orient", "done"})
    EXPECT_NE(std::find(modes.begin(), modes.end(), stage), modes.end()) << "no tile shows the " << stage << " stage";
  check_sheet("fig9", t, 0, "globalswarm render RUN(pose) --sheet 0,10,20,45,170,230");
}

}  // namespace
}  // namespace gs::tests
