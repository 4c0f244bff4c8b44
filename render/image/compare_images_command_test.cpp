// SPDX-License-Identifier: MIT
// `globalswarm compare-images` end to end: exit codes 0 / 1 / 2 and the printed metrics.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "render/image/image.h"

namespace fs = std::filesystem;
using gs::render::Image;

namespace {

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(GS_GLOBALSWARM_EXE) + " compare-images " + args + " 2>&1";
  CliRun r;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class CompareImagesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gs_cli_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    Image base{64, 64, 3, std::vector<std::uint8_t>(64 * 64 * 3, 120)};
    Image near = base;
    near.pixels[3 * (64 * 10 + 10)] = 122;  // one pixel, delta 2
    Image far = base;
    for (int x = 0; x < 20; ++x) far.pixels[3 * (64 * 30 + x) + 1] = 0;  // 20 pixels, delta 120
    gs::render::write_png(path("a.png"), base);
    gs::render::write_png(path("near.png"), near);
    gs::render::write_png(path("far.png"), far);
    gs::render::write_png(path("small.png"), Image{32, 64, 3, std::vector<std::uint8_t>(32 * 64 * 3, 120)});
    gs::write_file_atomic(path("corrupt.png"), std::string("\x89PNG\r\n\x1a\n garbage garbage", 25));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

}  // namespace

TEST_F(CompareImagesCli, SameWithinToleranceExitsZero) {
  const CliRun r = run(path("a.png") + " " + path("near.png"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("same within tolerance"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("differing pixels 1 "), std::string::npos) << r.out;
  EXPECT_EQ(run(path("a.png") + " " + path("a.png")).code, 0);
}

TEST_F(CompareImagesCli, DifferentExitsOneAndWritesDiff) {
  const CliRun r = run(path("a.png") + " " + path("far.png") + " --diff " + path("diff.png"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("max delta 120"), std::string::npos) << r.out;
  const Image d = gs::render::read_png(path("diff.png"));
  EXPECT_EQ(d.row(30)[0], 255);
  EXPECT_EQ(d.row(30)[1], 0);
  // Loose enough tolerances make the same pair pass.
  EXPECT_EQ(run(path("a.png") + " " + path("far.png") + " --max-delta 120 --max-fraction 0.01").code, 0);
  // A near-identical pair fails with zero tolerance.
  EXPECT_EQ(run(path("a.png") + " " + path("near.png") + " --max-delta 0").code, 1);
}

TEST_F(CompareImagesCli, SizeMismatchExitsOne) {
  const CliRun r = run(path("a.png") + " " + path("small.png"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("actual 32x64, expected 64x64"), std::string::npos) << r.out;
}

TEST_F(CompareImagesCli, ErrorsExitTwo) {
  CliRun r = run(path("a.png") + " " + path("corrupt.png"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(path("corrupt.png")), std::string::npos) << r.out;
  r = run(path("missing.png") + " " + path("a.png"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("missing.png"), std::string::npos) << r.out;
  EXPECT_EQ(run(path("a.png") + " " + path("a.png") + " --max-fraction 2").code, 2);
}
