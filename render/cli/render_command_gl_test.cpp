// SPDX-License-Identifier: MIT
// `globalswarm render` end to end, through the real binary: frames, video and sheet. GL: main()
// is tests/gl_test_main.cpp, which skips the binary, or fails it under GS_REQUIRE_ALL=1, when no
// OpenGL context can be made. The command's errors that need no context: render_command_test.cpp.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image/image.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;
};

Result run_shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Result r;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

Result run(const std::string& args) { return run_shell(std::string(GS_GLOBALSWARM_EXE) + " " + args); }

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("gs_render_cli_" + std::to_string(getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(RenderCommandTest, FramesVideoAndSheet) {
  const Result sim = run("run door --duration 1 --quiet --out " + dir_ + "/run");
  ASSERT_EQ(sim.code, 0) << sim.output;
  // robots.csv every 10 steps: snapshots at steps 0, 10, ..., 60 -> 7; every 2nd -> 4 frames.
  const Result r = run("render " + dir_ + "/run --out " + dir_ + "/frames --every 2 --size 320x180 --video " + dir_ +
                       "/door.mp4 --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", i);
    const gs::render::Image img = gs::render::read_png(dir_ + "/frames" + name);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 180);
  }
  EXPECT_FALSE(fs::exists(dir_ + "/frames/frame_000004.png"));
  ASSERT_TRUE(fs::exists(dir_ + "/door.mp4"));
  EXPECT_GT(fs::file_size(dir_ + "/door.mp4"), 1000u);

  // --video alone: the frames go to ffmpeg as raw RGB, and no PNG is written anywhere.
  const Result v = run("render " + dir_ + "/run --every 2 --size 320x180 --video " + dir_ + "/only.mp4 --quiet");
  ASSERT_EQ(v.code, 0) << v.output;
  ASSERT_TRUE(fs::exists(dir_ + "/only.mp4"));
  const Result probe = run_shell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 " +
      dir_ + "/only.mp4");
  ASSERT_EQ(probe.code, 0) << probe.output;
  EXPECT_EQ(probe.output.substr(0, probe.output.find_last_not_of("\n") + 1), "320,180,4") << probe.output;
  for (const auto& e : fs::recursive_directory_iterator(dir_))
    EXPECT_FALSE(e.path().extension() == ".png" && e.path().parent_path() != fs::path(dir_ + "/frames")) << e.path();
  const Result no_out = run("render " + dir_ + "/run --size 320x180");
  EXPECT_EQ(no_out.code, 2) << no_out.output;
  EXPECT_NE(no_out.output.find("--out is required"), std::string::npos) << no_out.output;

  const Result s = run("render " + dir_ + "/run --sheet 0,0.5,1 --size 200x120 --out " + dir_ + "/sheet.png --quiet");
  ASSERT_EQ(s.code, 0) << s.output;
  const gs::render::Image sheet = gs::render::read_png(dir_ + "/sheet.png");
  EXPECT_EQ(sheet.width, 3 * 200 + 4 * 8);
  EXPECT_EQ(sheet.height, 120 + 2 * 8);

  const Result late = run("render " + dir_ + "/run --sheet 0,5 --out " + dir_ + "/late.png");
  EXPECT_EQ(late.code, 2) << late.output;
  EXPECT_NE(late.output.find("after the last saved frame"), std::string::npos) << late.output;
  EXPECT_FALSE(fs::exists(dir_ + "/late.png"));
}

}  // namespace
