// SPDX-License-Identifier: MIT
// A frame rendered live is identical to the same frame rendered from the saved run (GL: main()
// is tests/gl_test_main.cpp, which skips the binary, or fails it under GS_REQUIRE_ALL=1, without
// an OpenGL context).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/run.h"
#include "core/scenario.h"
#include "render/live_frames.h"
#include "render/run_reader.h"
#include "tests/gl_test_main.h"

namespace gs::render {
namespace {

namespace fs = std::filesystem;

void check_live_equals_replay(const std::string& scenario, double duration_s, long every_steps) {
  const std::string dir =
      (fs::temp_directory_path() / ("gs_live_replay_" + std::to_string(getpid()) + "_" + scenario)).string();
  fs::remove_all(dir);
  Scenario s = load_scenario(scenario);
  s.run.duration_s = duration_s;
  prepare_for_frames(s, every_steps);
  LiveFrameOptions o;
  o.frames_dir = dir + "/frames";
  o.every_steps = every_steps;
  o.view.width_px = 640;
  o.view.height_px = 360;
  long live_frames = 0;
  {
    LiveFrameObserver live(s, o);
    RunOptions ro;
    ro.out_dir = dir;
    ro.quiet = true;
    ro.observers.push_back(&live);
    run_scenario(s, ro);
    live_frames = live.frames();
  }
  const RunData run = load_run(dir);
  ASSERT_GE(live_frames, 3);
  Renderer& renderer = tests::test_renderer();
  ReplayCursor cursor(run);
  std::size_t i = 0;
  for (long f = 0; f < live_frames; ++f) {
    while (i < run.snapshots.size() && run.snapshots[i].step < f * every_steps) ++i;
    ASSERT_LT(i, run.snapshots.size());
    ASSERT_EQ(run.snapshots[i].step, f * every_steps) << "robots.csv lacks the step of live frame " << f;
    const Image replayed = renderer.render(cursor.scene(i), o.view);
    const Image live = read_png(o.frames_dir + "/" + frame_file_name(f));
    EXPECT_EQ(pixel_sha256(live), pixel_sha256(replayed)) << scenario << " frame " << f;
  }
  fs::remove_all(dir);
}

TEST(LiveReplayTest, DoorFramesAreIdentical) { check_live_equals_replay("door", 1.0, 15); }
// The line task carries a target line and angle; its robots.csv stride (10) is reduced to 5.
TEST(LiveReplayTest, LineFramesAreIdentical) { check_live_equals_replay("line", 1.0, 15); }
TEST(LiveReplayTest, PoseFramesAreIdentical) { check_live_equals_replay("pose", 1.0, 20); }

}  // namespace
}  // namespace gs::render
