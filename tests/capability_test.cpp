// SPDX-License-Identifier: MIT
// The rules of tests/capability.h, in death tests (each case runs in a child process): a missing
// capability skips (exit 77) with its reason, or fails (exit 1) naming it under GS_REQUIRE_ALL=1;
// the camera is never required; GS_TEST_WITHOUT makes a capability missing without its probe.
#include "tests/capability.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace gs::tests {
namespace {

using ::testing::ExitedWithCode;

// Sets the two variables for one test and restores them afterwards.
class Environment : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* v : {"GS_REQUIRE_ALL", "GS_TEST_WITHOUT"}) {
      const char* x = std::getenv(v);
      saved_.push_back(x != nullptr ? std::optional<std::string>(x) : std::nullopt);
      unsetenv(v);
    }
  }
  void TearDown() override {
    const char* names[] = {"GS_REQUIRE_ALL", "GS_TEST_WITHOUT"};
    for (int i = 0; i < 2; ++i) {
      if (saved_[i]) {
        setenv(names[i], saved_[i]->c_str(), 1);
      } else {
        unsetenv(names[i]);
      }
    }
  }
  std::vector<std::optional<std::string>> saved_;
};

using Capability = Environment;

TEST_F(Capability, MissingSkipsWithTheReason) {
  EXPECT_EXIT(missing_capability("browser", "/usr/bin/chromium not found"), ExitedWithCode(77),
              "SKIPPED: capability 'browser' is missing: /usr/bin/chromium not found \\(GS_REQUIRE_ALL=1 makes this a "
              "failure\\)");
}

TEST_F(Capability, RequireAllMakesItAFailureThatNamesIt) {
  setenv("GS_REQUIRE_ALL", "1", 1);
  EXPECT_TRUE(require_all());
  EXPECT_EXIT(missing_capability("mpi", "mpirun not found"), ExitedWithCode(1),
              "FAILED: required capability 'mpi' is missing \\(GS_REQUIRE_ALL=1\\): mpirun not found");
}

TEST_F(Capability, ZeroFalseAndEmptyDoNotRequire) {
  for (const char* v : {"", "0", "false"}) {
    setenv("GS_REQUIRE_ALL", v, 1);
    EXPECT_FALSE(require_all()) << "'" << v << "'";
  }
  setenv("GS_REQUIRE_ALL", "0", 1);
  EXPECT_EXIT(missing_capability("gl", "no context"), ExitedWithCode(77), "SKIPPED: capability 'gl'");
}

TEST_F(Capability, TheCameraIsNeverRequired) {
  setenv("GS_REQUIRE_ALL", "1", 1);
  EXPECT_TRUE(never_required("camera"));
  EXPECT_FALSE(never_required("gl"));
  EXPECT_EXIT(missing_capability("camera", "no /dev/video0"), ExitedWithCode(77),
              "SKIPPED: capability 'camera' is missing: no /dev/video0 \\(never required\\)");
  EXPECT_TRUE(missing_capability_tolerated("camera", "no /dev/video0"));
}

TEST_F(Capability, APresentCapabilityReturns) {
  setenv("GS_REQUIRE_ALL", "1", 1);
  int probes = 0;
  require_capability("gl", [&] {
    ++probes;
    return std::string();
  });
  EXPECT_EQ(probes, 1);
}

TEST_F(Capability, AFailingProbeGivesItsReason) {
  setenv("GS_REQUIRE_ALL", "1", 1);
  EXPECT_EXIT(require_capability("simavr", [] { return std::string("firmware ELF not built"); }), ExitedWithCode(1),
              "FAILED: required capability 'simavr' is missing \\(GS_REQUIRE_ALL=1\\): firmware ELF not built");
}

TEST_F(Capability, TestWithoutNamesCapabilitiesMissingWithoutProbing) {
  setenv("GS_TEST_WITHOUT", "browser,gl", 1);
  EXPECT_TRUE(disabled_by_environment("gl"));
  EXPECT_TRUE(disabled_by_environment("browser"));
  EXPECT_FALSE(disabled_by_environment("g"));  // whole names only
  EXPECT_FALSE(disabled_by_environment("mpi"));
  EXPECT_EXIT(require_capability("gl",
                                 [] {
                                   std::abort();  // never called: GS_TEST_WITHOUT decides first
                                   return std::string();
                                 }),
              ExitedWithCode(77), "SKIPPED: capability 'gl' is missing: GS_TEST_WITHOUT=browser,gl names it");
}

TEST_F(Capability, ADegradedResultIsToleratedOnlyWithoutRequireAll) {
  EXPECT_TRUE(missing_capability_tolerated("ffmpeg", "no ffmpeg command"));
  setenv("GS_REQUIRE_ALL", "1", 1);
  EXPECT_FALSE(missing_capability_tolerated("ffmpeg", "no ffmpeg command"));
}

}  // namespace
}  // namespace gs::tests
