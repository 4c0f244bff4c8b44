// SPDX-License-Identifier: MIT
// `globalswarm lights` as a process, against the fake firmware in this test's process.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "hardware/fake_firmware.h"

extern char** environ;

namespace gs::hardware {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

FakeFirmwareOptions fake_at(const std::string& link, bool reset_on_open = true) {
  FakeFirmwareOptions o;
  o.link_path = link;
  o.reset_on_open = reset_on_open;
  return o;
}

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/gs-cli-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

struct Proc {
  pid_t pid = -1;
  int out_fd = -1;  // stdout + stderr
  std::string output;
  int status = -1;
  double seconds = 0;
  Clock::time_point t0;

  explicit Proc(std::vector<std::string> args) {
    args.insert(args.begin(), GS_BINARY);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int p[2];
    EXPECT_EQ(::pipe2(p, O_CLOEXEC), 0);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, p[1], 1);
    posix_spawn_file_actions_adddup2(&fa, p[1], 2);
    t0 = Clock::now();
    EXPECT_EQ(posix_spawn(&pid, GS_BINARY, &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    ::close(p[1]);
    out_fd = p[0];
  }
  // Waits (bounded) for exit; kills it on timeout. Returns the exit code (-1 on signal/timeout).
  int wait(double timeout_s = 10) {
    char buf[4096];
    while (std::chrono::duration<double>(Clock::now() - t0).count() < timeout_s) {
      pollfd q{out_fd, POLLIN, 0};
      if (::poll(&q, 1, 20) > 0) {
        ssize_t n = ::read(out_fd, buf, sizeof buf);
        if (n > 0) output.append(buf, std::size_t(n));
      }
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        ssize_t n;
        while ((n = ::read(out_fd, buf, sizeof buf)) > 0) output.append(buf, std::size_t(n));
        ::close(out_fd);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    ::close(out_fd);
    ADD_FAILURE() << "timed out; output so far: " << output;
    return -1;
  }
};

TEST(LightsCommand, SetsHoldsAndSwitchesOff) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig"));
  Proc p({"lights", "--port", fw.path(), "--set", "N,E", "--hold", "1.3"});
  EXPECT_EQ(p.wait(), 0) << p.output;
  EXPECT_NE(p.output.find("lights on: 0x05 N,E"), std::string::npos) << p.output;
  auto h = fw.mask_history();
  ASSERT_GE(h.size(), 3u);
  EXPECT_EQ(h[h.size() - 2].mask, 0x05);
  EXPECT_EQ(h.back().mask, 0x00);
  EXPECT_GE(h.back().t_s - h[h.size() - 2].t_s, 1.25);  // held past the 1 s firmware timeout
  EXPECT_EQ(fw.timeouts(), 0);
  EXPECT_EQ(fw.mask(), 0);
}

TEST(LightsCommand, MaskOffAndQuery) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig", false));
  Proc a({"lights", "--port", fw.path(), "--mask", "0x90", "--hold", "0", "--ready-wait", "0.1"});
  EXPECT_EQ(a.wait(), 0) << a.output;
  EXPECT_EQ(fw.mask(), 0);
  bool saw = false;
  for (auto& c : fw.mask_history()) saw |= c.mask == 0x90;
  EXPECT_TRUE(saw);
  Proc q({"lights", "--port", fw.path(), "--query", "--ready-wait", "0.1"});
  EXPECT_EQ(q.wait(), 0) << q.output;
  EXPECT_NE(q.output.find("state 0x00"), std::string::npos) << q.output;
  Proc o({"lights", "--port", fw.path(), "--off", "--ready-wait", "0.1"});
  EXPECT_EQ(o.wait(), 0) << o.output;
  EXPECT_NE(o.output.find("lights off"), std::string::npos);
}

TEST(LightsCommand, SigtermSwitchesTheLightsOff) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig"));
  Proc p({"lights", "--port", fw.path(), "--set", "SW"});
  const auto t0 = Clock::now();
  while (fw.mask() != 0x20 && Clock::now() - t0 < 3s) std::this_thread::sleep_for(5ms);
  ASSERT_EQ(fw.mask(), 0x20);
  std::this_thread::sleep_for(200ms);
  ::kill(p.pid, SIGTERM);
  EXPECT_EQ(p.wait(), 0) << p.output;
  EXPECT_EQ(fw.mask(), 0);
  EXPECT_EQ(fw.timeouts(), 0);  // switched off by command, not by the firmware's timeout
  EXPECT_NE(p.output.find("signal 15"), std::string::npos) << p.output;
}

TEST(LightsCommand, AMissingPortFailsAtOnce) {
  Proc p({"lights", "--port", "/dev/does-not-exist-gs", "--set", "N"});
  EXPECT_EQ(p.wait(), 2);
  EXPECT_LT(p.seconds, 1.0);
  EXPECT_NE(p.output.find("/dev/does-not-exist-gs"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("no such port"), std::string::npos) << p.output;
}

TEST(LightsCommand, ASilentPortFailsWithinFiveSeconds) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig", false));
  fw.set_mute(true);
  Proc p({"lights", "--port", fw.path(), "--set", "N"});  // default 3 s READY wait
  EXPECT_EQ(p.wait(), 2);
  EXPECT_LT(p.seconds, 5.0);
  EXPECT_NE(p.output.find("does not answer"), std::string::npos) << p.output;
}

TEST(LightsCommand, BadArgumentsAreRejected) {
  Proc a({"lights", "--port", "/dev/null", "--set", "N,UP"});
  EXPECT_EQ(a.wait(), 2);
  EXPECT_NE(a.output.find("'UP'"), std::string::npos) << a.output;
  Proc b({"lights", "--port", "/dev/null", "--mask", "300"});
  EXPECT_EQ(b.wait(), 2);
  EXPECT_NE(b.output.find("0..255"), std::string::npos) << b.output;
  Proc c({"lights", "--port", "/dev/null", "--off", "--query"});
  EXPECT_EQ(c.wait(), 2);
  EXPECT_NE(c.output.find("exactly one"), std::string::npos) << c.output;
  Proc e({"lights", "--port", "/dev/null", "--off"});
  EXPECT_EQ(e.wait(), 2);
  EXPECT_NE(e.output.find("not a serial port"), std::string::npos) << e.output;
}

}  // namespace
}  // namespace gs::hardware
