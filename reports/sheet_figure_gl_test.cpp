// SPDX-License-Identifier: MIT
// Every contact-sheet definition renders (label gl): each built-in kind = "sheet" definition,
// its runs shortened to 3 s, through render_sheet_figure() as `globalswarm figure NAME` runs it.
// main() is tests/gl_test_main.cpp: skipped (exit 77) when no OpenGL context can be made, before
// any test runs, or failed then under GS_REQUIRE_ALL=1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "reports/figure_def.h"
#include "reports/sheet_figure.h"
#include "render/image/image.h"

namespace gs::reports {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> sheet_names() {
  std::vector<std::string> v;
  for (const BuiltinFigure& b : builtin_figures())
    if (load_figure_spec(b.name).kind == FigureKind::sheet) v.push_back(b.name);
  return v;
}

std::string temp_dir(const std::string& name) {
  return (fs::temp_directory_path() / ("gs_sheet_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

class EverySheet : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySheet, RendersOnePngOfItsTilesAndLeavesNoRuns) {
  FigureSpec spec = load_figure_spec(GetParam());
  spec.quick_duration_s = 3;  // frames every 10 steps: 19 frames per run
  const std::string dir = temp_dir(GetParam());
  fs::remove_all(dir);
  FigureRunOptions opt;
  opt.quick = true;
  opt.jobs = 2;
  opt.quiet = true;
  const std::vector<std::string> files = render_sheet_figure(spec, dir, opt);
  ASSERT_EQ(files, (std::vector<std::string>{dir + "/" + spec.name + ".png"}));
  // Only the PNG is left: the scratch run folder is removed.
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  EXPECT_EQ(left, (std::set<std::string>{spec.name + ".png"}));

  const render::Image img = render::read_png(files[0]);
  const int tw = spec.sheet.tile_width_px, th = spec.sheet.tile_height_px, gap = 8;
  // One line of tiles per row, one column per time: at least the explicit times and fractions
  // that differ in a 3 s run (with frames = "mode-switches": the first frame and the end), at
  // most all of them (max_frames).
  EXPECT_EQ(img.height, static_cast<int>(spec.sheet.rows.size()) * (th + gap) + gap);
  ASSERT_EQ((img.width - gap) % (tw + gap), 0) << img.width;
  const int columns = (img.width - gap) / (tw + gap);
  EXPECT_GE(columns, 2);
  EXPECT_LE(columns, spec.sheet.mode_switches
                         ? spec.sheet.max_frames
                         : static_cast<int>(spec.sheet.times_s.size() + spec.sheet.fractions.size()) +
                               spec.sheet.target_switches);
  // Every tile has a drawn scene (not the white background): count non-white pixels per tile.
  for (std::size_t r = 0; r < spec.sheet.rows.size(); ++r)
    for (int c = 0; c < columns; ++c) {
      long ink = 0;
      const int x0 = gap + c * (tw + gap), y0 = gap + static_cast<int>(r) * (th + gap);
      for (int y = y0; y < y0 + th; y += 3)
        for (int x = x0; x < x0 + tw; x += 3) {
          const std::uint8_t* p = img.row(y) + static_cast<std::size_t>(x) * img.channels;
          if (p[0] < 200 || p[1] < 200 || p[2] < 200) ++ink;
        }
      EXPECT_GT(ink, 100) << spec.name << " tile " << r << "," << c << " is empty";
    }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Builtin, EverySheet, ::testing::ValuesIn(sheet_names()),
                         [](const auto& info) { return info.param; });

TEST(SheetFigure, TheThreeTimeKindsOfAMadeUpDefinition) {
  // A 2 s door run at 0.5 s (explicit), 1/2 and the end (fractions, rounded to 0.5 s).
  const std::string dir = temp_dir("custom");
  fs::remove_all(dir);
  const FigureSpec spec = parse_figure_spec(R"toml(
[figure]
name = "door_sheet"
kind = "sheet"
[[run]]
id = "d"
scenario = "door"
overrides = ["run.duration_s=2"]
seeds = [3]
[sheet]
tile_width_px = 160
tile_height_px = 90
times_s = [0.5]
fractions = [0.5, 1]
round_s = 0.5
[[sheet.row]]
run = "d"
label = "door"
)toml",
                                            "door_sheet.toml");
  FigureRunOptions opt;
  opt.quiet = true;
  const auto files = render_sheet_figure(spec, dir, opt);
  const render::Image img = render::read_png(files.at(0));
  EXPECT_EQ(img.width, 3 * (160 + 8) + 8);
  EXPECT_EQ(img.height, 90 + 2 * 8);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gs::reports
