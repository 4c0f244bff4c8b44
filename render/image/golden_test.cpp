// SPDX-License-Identifier: MIT
// The golden machinery in temporary directories (never the real tests/golden).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image/golden.h"

namespace fs = std::filesystem;
using gs::render::GoldenOptions;
using gs::render::Image;

namespace {

// A 64x64 grey image with a dark 10x10 square at (x0, 20).
Image scene(int x0, int channels = 3) {
  Image img{64, 64, channels, std::vector<std::uint8_t>(64 * 64 * channels, 200)};
  for (int y = 20; y < 30; ++y)
    for (int x = x0; x < x0 + 10; ++x)
      for (int c = 0; c < 3; ++c) img.row(y)[x * channels + c] = 30;
  return img;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class Golden : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("gs_golden_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    opt_.suite = "frames";
    opt_.command = "unit test scene";
    opt_.renderer = "test renderer";
    opt_.golden_dir = (root_ / "golden").string();
    opt_.out_dir = (root_ / "out").string();
    opt_.update = false;
    ::unsetenv("GLOBALSWARM_UPDATE_GOLDEN");
  }
  void TearDown() override { fs::remove_all(root_); }
  GoldenOptions updating() const {
    GoldenOptions o = opt_;
    o.update = true;
    return o;
  }
  std::string manifest() const { return opt_.golden_dir + "/manifest.toml"; }
  fs::path root_;
  GoldenOptions opt_;
};

}  // namespace

TEST_F(Golden, MissingBaselineFailsWithInstructions) {
  const auto r = gs::render::check_golden("start", scene(20), opt_);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(contains(r.message, "no baseline")) << r.message;
  EXPECT_TRUE(contains(r.message, "GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden")) << r.message;
  // The message names the files written for it.
  EXPECT_TRUE(contains(r.message, opt_.out_dir + "/frames/start.actual.png")) << r.message;
  EXPECT_TRUE(contains(r.message, opt_.out_dir + "/index.html")) << r.message;
  EXPECT_TRUE(fs::exists(opt_.out_dir + "/frames/start.actual.png"));
  EXPECT_TRUE(contains(gs::read_file(opt_.out_dir + "/index.html"), "frames/start"));
}

TEST_F(Golden, UpdateThenCheckRoundTrip) {
  const Image img = scene(20);
  EXPECT_FALSE(gs::render::check_golden("start", img, opt_).passed);  // leaves a failure record
  auto u = gs::render::check_golden("start", img, updating());
  EXPECT_TRUE(u.passed);
  EXPECT_TRUE(u.updated) << u.message;
  const std::string baseline = opt_.golden_dir + "/frames/start.png";
  EXPECT_EQ(gs::render::read_png(baseline).pixels, img.pixels);
  const auto entries = gs::render::read_golden_manifest(manifest());
  ASSERT_EQ(entries.count("frames/start"), 1u);
  const auto& e = entries.at("frames/start");
  EXPECT_EQ(e.sha256, gs::render::pixel_sha256(img));
  EXPECT_EQ(e.width, 64);
  EXPECT_EQ(e.height, 64);
  EXPECT_EQ(e.command, "unit test scene");
  EXPECT_EQ(e.renderer, "test renderer");
  EXPECT_EQ(e.tolerance.max_delta, 2);
  EXPECT_DOUBLE_EQ(e.tolerance.max_fraction, 0.001);
  // The update cleared the earlier failure from golden-out.
  EXPECT_FALSE(fs::exists(opt_.out_dir + "/frames/start.actual.png"));
  EXPECT_FALSE(contains(gs::read_file(opt_.out_dir + "/index.html"), "frames/start"));

  const auto r = gs::render::check_golden("start", img, opt_);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_TRUE(contains(r.message, "identical")) << r.message;
  // RGBA input with the same colours is the same image; a second update changes nothing.
  EXPECT_TRUE(gs::render::check_golden("start", scene(20, 4), opt_).passed);
  const auto before = fs::last_write_time(baseline);
  EXPECT_FALSE(gs::render::check_golden("start", img, updating()).updated);
  EXPECT_EQ(fs::last_write_time(baseline), before);
}

TEST_F(Golden, SmallChangePassesShiftFailsWithFiles) {
  ASSERT_TRUE(gs::render::check_golden("start", scene(20), updating()).passed);
  Image near = scene(20);
  near.row(5)[3 * 5] = 201;
  const auto ok = gs::render::check_golden("start", near, opt_);
  EXPECT_TRUE(ok.passed) << ok.message;
  EXPECT_EQ(ok.metrics.differing_pixels, 1);

  // Shift by 3 px: 60 pixels differ by 170.
  const auto bad = gs::render::check_golden("start", scene(23), opt_);
  EXPECT_FALSE(bad.passed);
  EXPECT_EQ(bad.metrics.differing_pixels, 60);
  EXPECT_EQ(bad.metrics.max_delta, 170);
  for (const std::string& p : {bad.actual_path, bad.expected_path, bad.diff_path, bad.index_path}) {
    EXPECT_TRUE(fs::exists(p)) << p;
    EXPECT_TRUE(contains(bad.message, p)) << bad.message;
  }
  EXPECT_EQ(bad.actual_path, opt_.out_dir + "/frames/start.actual.png");
  EXPECT_EQ(gs::render::read_png(bad.actual_path).pixels, scene(23).pixels);
  EXPECT_EQ(gs::render::read_png(bad.expected_path).pixels, scene(20).pixels);
  EXPECT_EQ(gs::render::read_png(bad.diff_path).row(20)[3 * 20], 255);  // red where the square left
  EXPECT_TRUE(contains(bad.message, "max delta 170")) << bad.message;
  const std::string index = gs::read_file(bad.index_path);
  EXPECT_TRUE(contains(index, "frames/start.diff.png")) << index;
  EXPECT_TRUE(contains(index, "differing pixels 60")) << index;
  // The renderer that made the baseline is named when it differs from this run's.
  GoldenOptions other = opt_;
  other.renderer = "another renderer";
  EXPECT_TRUE(contains(gs::render::check_golden("start", scene(23), other).message, "another renderer"));
}

TEST_F(Golden, SizeChangeFails) {
  ASSERT_TRUE(gs::render::check_golden("start", scene(20), updating()).passed);
  Image small{32, 32, 3, std::vector<std::uint8_t>(32 * 32 * 3, 200)};
  const auto r = gs::render::check_golden("start", small, opt_);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(contains(r.message, "actual 32x32, expected 64x64")) << r.message;
}

TEST_F(Golden, ManifestKeepsOtherEntriesAndHandTolerances) {
  ASSERT_TRUE(gs::render::check_golden("a", scene(10), updating()).passed);
  GoldenOptions plots = updating();
  plots.suite = "plots";
  plots.renderer = "cairo";
  plots.tolerance = gs::render::CompareOptions{0, 0.0};
  ASSERT_TRUE(gs::render::check_golden("fig2", scene(30), plots).passed);
  auto entries = gs::render::read_golden_manifest(manifest());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries.at("plots/fig2").renderer, "cairo");
  EXPECT_EQ(entries.at("plots/fig2").tolerance.max_delta, 0);
  // A hand-loosened tolerance survives a later update that does not set one.
  entries.at("frames/a").tolerance = {5, 0.5};
  gs::render::write_golden_manifest(manifest(), entries);
  ASSERT_TRUE(gs::render::check_golden("a", scene(11), updating()).updated);
  entries = gs::render::read_golden_manifest(manifest());
  EXPECT_EQ(entries.at("frames/a").tolerance.max_delta, 5);
  EXPECT_EQ(entries.at("frames/a").sha256, gs::render::pixel_sha256(scene(11)));
  EXPECT_EQ(entries.at("plots/fig2").sha256, gs::render::pixel_sha256(scene(30)));
}

TEST_F(Golden, ParallelUpdatesKeepEveryEntry) {
  constexpr int kProcs = 6;
  gs::make_dirs(opt_.golden_dir);
  std::vector<pid_t> kids;
  for (int i = 0; i < kProcs; ++i) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      bool ok = true;
      for (int k = 0; k < 5; ++k)  // repeated rewrites widen the race window
        ok = ok && gs::render::check_golden("p" + std::to_string(i), scene(5 + i + k), updating()).passed;
      ::_exit(ok ? 0 : 1);
    }
    kids.push_back(pid);
  }
  for (pid_t pid : kids) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const auto entries = gs::render::read_golden_manifest(manifest());
  ASSERT_EQ(entries.size(), static_cast<std::size_t>(kProcs));
  for (int i = 0; i < kProcs; ++i)
    EXPECT_EQ(entries.at("frames/p" + std::to_string(i)).sha256, gs::render::pixel_sha256(scene(5 + i + 4)));
}

TEST_F(Golden, StaleManifestEntryFails) {
  ASSERT_TRUE(gs::render::check_golden("start", scene(20), updating()).passed);
  auto entries = gs::render::read_golden_manifest(manifest());
  entries.at("frames/start").sha256 = std::string(64, '0');
  gs::render::write_golden_manifest(manifest(), entries);
  const auto r = gs::render::check_golden("start", scene(20), opt_);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(contains(r.message, "does not match the baseline")) << r.message;
}

TEST_F(Golden, EnvironmentSelectsUpdateAndOutDir) {
  GoldenOptions o = opt_;
  o.update.reset();
  o.out_dir.clear();
  const std::string env_out = (root_ / "env-out").string();
  ::setenv("GLOBALSWARM_GOLDEN_OUT", env_out.c_str(), 1);
  EXPECT_FALSE(gs::render::check_golden("start", scene(20), o).passed);
  EXPECT_TRUE(fs::exists(env_out + "/frames/start.actual.png"));
  ::setenv("GLOBALSWARM_UPDATE_GOLDEN", "1", 1);
  EXPECT_TRUE(gs::render::check_golden("start", scene(20), o).updated);
  ::unsetenv("GLOBALSWARM_UPDATE_GOLDEN");
  ::unsetenv("GLOBALSWARM_GOLDEN_OUT");
  EXPECT_TRUE(gs::render::check_golden("start", scene(20), opt_).passed);
}

TEST_F(Golden, CiNeverUpdatesTheBaselines) {
  const char* ci = std::getenv("CI");
  const std::string saved = ci ? ci : "";
  GoldenOptions o = opt_;
  o.update.reset();
  o.golden_dir.clear();  // the real tests/golden: the refusal comes before anything is written
  ::setenv("GLOBALSWARM_UPDATE_GOLDEN", "1", 1);
  ::setenv("CI", "true", 1);
  try {
    gs::render::check_golden("ci_refusal_probe", scene(20), o);
    ADD_FAILURE() << "an update under CI was accepted";
  } catch (const gs::Error& e) {
    EXPECT_TRUE(contains(e.what(), "CI never updates the baselines")) << e.what();
  }
  // With a directory of its own (as these tests use) the environment still selects update mode.
  o.golden_dir = opt_.golden_dir;
  EXPECT_TRUE(gs::render::check_golden("start", scene(20), o).updated);
  ::unsetenv("GLOBALSWARM_UPDATE_GOLDEN");
  if (ci) ::setenv("CI", saved.c_str(), 1);
  else ::unsetenv("CI");
}

TEST_F(Golden, BadInputsAreErrors) {
  EXPECT_THROW(gs::render::check_golden("../escape", scene(20), opt_), gs::Error);
  EXPECT_THROW(gs::render::check_golden("", scene(20), opt_), gs::Error);
  gs::make_dirs(opt_.golden_dir);
  gs::write_file_atomic(manifest(), "[images.\"frames/x\"]\nsuite = \"frames\"\nname = 3\n");
  try {
    gs::render::read_golden_manifest(manifest());
    FAIL() << "no error";
  } catch (const gs::Error& e) {
    EXPECT_TRUE(contains(e.what(), manifest() + ":3: field 'images.frames/x.name'")) << e.what();
  }
  gs::write_file_atomic(manifest(), "[images\nbroken");
  EXPECT_THROW(gs::render::read_golden_manifest(manifest()), gs::Error);
}
