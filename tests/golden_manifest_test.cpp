// SPDX-License-Identifier: MIT
// The one golden manifest (label golden, CPU): tests/golden/manifest.toml has an entry for every
// baseline PNG under tests/golden/ and a baseline for every entry; each entry names the command or
// scene that makes the image, its size, the SHA-256 of its decoded pixels (checked against the
// PNG), its tolerances and the renderer that made it (GL_RENDERER / GL_VERSION for GL images,
// cairo's version for plots). No other manifest of images exists in the source tree.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <set>

#include "core/atomic_file.h"
#include "render/image/golden.h"
#include "render/image/golden_report.h"
#include "render/image/image.h"
#include "tests/golden_state.h"

namespace gs::tests {
namespace {

namespace fs = std::filesystem;

bool is_hex64(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!std::isxdigit(static_cast<unsigned char>(c)) || std::isupper(static_cast<unsigned char>(c))) return false;
  return true;
}

TEST(GoldenManifest, OneManifestCoversEveryBaseline) {
  const std::string dir = golden_dir();
  // Updates in parallel test processes rewrite PNG and manifest under this lock.
  render::FileLock lock(dir + "/.manifest.lock");
  const auto entries = render::read_golden_manifest(dir + "/manifest.toml");
  ASSERT_FALSE(entries.empty()) << dir << "/manifest.toml has no entries";

  std::set<std::string> pngs;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png") {
      const fs::path rel = e.path().lexically_relative(dir);
      pngs.insert((rel.parent_path() / rel.stem()).generic_string());
    }
  for (const std::string& key : pngs)
    EXPECT_TRUE(entries.count(key)) << "baseline " << dir << "/" << key << ".png has no [images.\"" << key
                                    << "\"] entry in the manifest";

  std::set<std::string> suites;
  for (const auto& [key, e] : entries) {
    SCOPED_TRACE(key);
    suites.insert(e.suite);
    EXPECT_FALSE(e.command.empty()) << "no command or scene";
    EXPECT_FALSE(e.renderer.empty()) << "no renderer string";
    EXPECT_TRUE(is_hex64(e.sha256)) << "sha256 '" << e.sha256 << "' is not 64 lower-case hex digits";
    EXPECT_GE(e.tolerance.max_delta, 0);
    EXPECT_LE(e.tolerance.max_delta, 255);
    EXPECT_GE(e.tolerance.max_fraction, 0.0);
    EXPECT_LE(e.tolerance.max_fraction, 1.0);
    // Kept small: frames at most 640x360; plots and sheets at their normal size (under 2000 px).
    if (e.suite == "frames") EXPECT_TRUE(e.width <= 640 && e.height <= 360) << e.width << "x" << e.height;
    EXPECT_TRUE(e.width > 0 && e.height > 0 && e.width <= 2000 && e.height <= 2000) << e.width << "x" << e.height;
    // GL images name GL_RENDERER / GL_VERSION, cairo images cairo's version.
    if (e.suite == "frames" || e.suite == "sheets")
      EXPECT_NE(e.renderer.find(" / "), std::string::npos) << "GL renderer '" << e.renderer << "' lacks GL_VERSION";
    if (e.suite == "plots" || e.suite == "plot-features") {
      EXPECT_EQ(e.renderer.rfind("cairo ", 0), 0u) << e.renderer;
      EXPECT_TRUE(e.renderer.size() > 6 && std::isdigit(static_cast<unsigned char>(e.renderer[6])))
          << "no cairo version in '" << e.renderer << "'";
    }
    const std::string png = dir + "/" + key + ".png";
    if (!fs::exists(png)) {
      ADD_FAILURE() << "entry without baseline: " << png;
      continue;
    }
    const render::Image img = render::read_png(png);
    EXPECT_EQ(img.width, e.width);
    EXPECT_EQ(img.height, e.height);
    EXPECT_EQ(render::pixel_sha256(img), e.sha256) << "decoded pixels of " << png << " differ from the manifest";
  }
  for (const char* s : {"frames", "sheets", "plots", "plot-features", "image"})
    EXPECT_TRUE(suites.count(s)) << "no baselines of suite " << s;
}

TEST(GoldenManifest, NoOtherImageManifestInTheSourceTree) {
  const fs::path root = fs::path(golden_dir()).parent_path().parent_path();  // <source>/tests/golden
  ASSERT_TRUE(fs::exists(root / "CMakeLists.txt")) << root;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0 || name == "report")) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || name != "manifest.toml") continue;
    if (fs::equivalent(it->path(), fs::path(golden_dir()) / "manifest.toml")) continue;
    EXPECT_EQ(read_file(it->path().string()).find("[images."), std::string::npos)
        << it->path() << " is a second image manifest: baselines belong in tests/golden/manifest.toml";
  }
}

}  // namespace
}  // namespace gs::tests
