// SPDX-License-Identifier: MIT
// `globalswarm run` and `globalswarm scenarios` as processes: warnings reach stderr, one line
// each, and leave stdout and the exit code alone; what they write is in the current keys.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/atomic_file.h"

namespace {

namespace fs = std::filesystem;
const std::string kBin = GS_GLOBALSWARM;
const fs::path kWork = GS_CLI_TEST_DIR;

struct Result {
  int code = -1;
  std::string out, err;
};

// Runs the binary with arguments through the shell (from the source root, where ctest runs);
// stdout and stderr apart.
Result run(const std::string& args) {
  fs::create_directories(kWork);
  const fs::path err = kWork / ("stderr_" + std::to_string(getpid()) + ".txt");  // ctest runs tests in parallel
  Result r;
  const std::string cmd = kBin + " " + args + " 2>" + err.string();
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = gs::read_file(err.string());
  return r;
}

long lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

TEST(ScenarioCli, OldSetKeyRunsWithOneWarningLine) {
  const fs::path out = kWork / "old_set";
  fs::remove_all(out);
  Result r = run("run door --set controller.C=0.5 --duration 0.05 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "globalswarm: warning: --set controller.C=0.5: field 'controller.C': an old key, read as "
            "controller.torque.C\n");
  const std::string written = gs::read_file((out / "scenario.toml").string());
  EXPECT_NE(written.find("\nC = 0.5 "), std::string::npos) << written;
  EXPECT_EQ(written.find("[controller.line]"), std::string::npos);
  // The folder runs again without a warning.
  Result again = run("run " + (out / "scenario.toml").string() + " --quiet --out " + (kWork / "again").string());
  EXPECT_EQ(again.code, 0);
  EXPECT_EQ(again.err, "");
}

TEST(ScenarioCli, ShowPrintsAnOldFolderInTheCurrentKeys) {
  Result r = run("scenarios --show core/testdata/flat_keys/pose/scenario.toml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("[controller.pose]"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("pose_x_m"), std::string::npos);
  EXPECT_EQ(r.out.find("[controller.line]"), std::string::npos);
  EXPECT_EQ(lines(r.err), 13) << r.err;  // 12 keys Alg. 2 reads, and one line for the rest
  EXPECT_EQ(r.err.rfind("globalswarm: warning: core/testdata/flat_keys/pose/scenario.toml:", 0), 0u) << r.err;
  // A built-in: no warning.
  Result b = run("scenarios --show pose");
  EXPECT_EQ(b.code, 0);
  EXPECT_EQ(b.err, "");
  EXPECT_NE(b.out.find("C_m = 0.9"), std::string::npos) << b.out;
}

TEST(ScenarioCli, RemovedControllerTypeExitsTwoWithWhatToUse) {
  Result r = run("run pose --set controller.type=pose-prev --quiet --out " + (kWork / "removed").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("globalswarm: error: --set controller.type=pose-prev"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\"pose-prev\" was removed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(kWork / "removed" / "trajectory.csv"));
}

}  // namespace
