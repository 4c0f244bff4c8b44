// SPDX-License-Identifier: MIT
// `globalswarm render` through the real binary, where no OpenGL context is needed: a missing run
// folder is a clear error (exit 2) and writes nothing. Drawing: render_command_gl_test.cpp.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(GS_GLOBALSWARM_EXE) + " " + args + " 2>&1";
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

TEST(RenderCommandTest, MissingRunFolderIsAClearError) {
  const std::string dir = (fs::temp_directory_path() / ("gs_render_cli_" + std::to_string(getpid()))).string();
  fs::remove_all(dir);
  const Result r = run("render " + dir + "/nope --out " + dir + "/frames");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("globalswarm: error: " + dir + "/nope: run folder not found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/frames"));
  fs::remove_all(dir);
}

}  // namespace
