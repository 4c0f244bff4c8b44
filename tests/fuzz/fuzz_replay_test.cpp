// SPDX-License-Identifier: MIT
// Replays every seed (corpus/<target>/) and every input that once was a finding
// (regressions/<target>/) through the fuzz targets' entries, in the normal test suite, so that a
// fix that regresses fails `make test` (and `make sanitize`, where ASan/UBSan watch the replay).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_target.h"

namespace {

namespace fs = std::filesystem;
using Entry = int (*)(const std::uint8_t*, std::size_t);

struct Target {
  const char* name;
  Entry entry;
};
const Target kTargets[] = {
    {"scenario_toml", gs::fuzz::scenario_toml},
    {"sweep_toml", gs::fuzz::sweep_toml},
    {"figure_toml", gs::fuzz::figure_toml},
    {"recording_csv", gs::fuzz::recording_csv},
    {"tracker_lines", gs::fuzz::tracker_lines},
    {"rig_replies", gs::fuzz::rig_replies},
    {"firmware_commands", gs::fuzz::firmware_commands},
    {"png_reader", gs::fuzz::png_reader},
};

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The test's name shows the target, not the struct's bytes.
void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }

class FuzzReplay : public ::testing::TestWithParam<Target> {};

void replay(const Target& t, const std::vector<fs::path>& files) {
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const std::string bytes = slurp(f);
    // A copy of exactly the input's size (as libFuzzer passes it), so an overread is seen by ASan.
    std::vector<std::uint8_t> buf(bytes.begin(), bytes.end());
    try {
      EXPECT_EQ(t.entry(buf.data(), buf.size()), 0);
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

TEST_P(FuzzReplay, SeedsAndRegressions) {
  const fs::path dir(GS_FUZZ_DIR);
  const auto seeds = files_in(dir / "corpus" / GetParam().name);
  ASSERT_GE(seeds.size(), 3u) << "the seed corpus of " << GetParam().name << " is missing";
  replay(GetParam(), seeds);
  // Inputs that once were findings, each named for what it found (none for a target that never
  // had one).
  replay(GetParam(), files_in(dir / "regressions" / GetParam().name));
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
