// SPDX-License-Identifier: MIT
// `globalswarm validate` and `globalswarm virtual-rig` as processes: the closed loop end to end,
// stops on signals and tracker silence with the lights off, malformed tracker lines.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/recording.h"
#include "core/scenario.h"
#include "hardware/fake_firmware.h"
#include "hardware/tracker_server.h"
#include "hardware/virtual_table.h"

extern char** environ;

namespace gs::hardware {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/gs-validate-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

// A child process of the globalswarm binary; stdout and stderr go to one pipe. Every wait is bounded.
struct Proc {
  pid_t pid = -1;
  int out_fd = -1;
  std::string output;
  int status = -1;
  bool done = false;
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
  ~Proc() {
    if (!done && pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    if (out_fd >= 0) ::close(out_fd);
  }
  void pump(int ms) {
    char buf[4096];
    pollfd q{out_fd, POLLIN, 0};
    if (::poll(&q, 1, ms) > 0) {
      ssize_t n = ::read(out_fd, buf, sizeof buf);
      if (n > 0) output.append(buf, std::size_t(n));
    }
  }
  // Reads output until it holds `n` complete lines (bounded).
  bool wait_lines(int n, double timeout_s) {
    while (std::chrono::duration<double>(Clock::now() - t0).count() < timeout_s) {
      int lines = 0;
      for (char c : output) lines += c == '\n';
      if (lines >= n) return true;
      pump(20);
    }
    return false;
  }
  std::string line(int k) const {
    std::istringstream in(output);
    std::string l;
    for (int i = 0; i <= k && std::getline(in, l); ++i) {
    }
    return l;
  }
  // Waits (bounded) for exit; kills it on timeout. Exit code, or -1 on a signal or timeout.
  int wait(double timeout_s) {
    const auto start = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - start).count() < timeout_s) {
      pump(20);
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        done = true;
        char buf[4096];
        ssize_t n;
        while ((n = ::read(out_fd, buf, sizeof buf)) > 0) output.append(buf, std::size_t(n));
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    done = true;
    ADD_FAILURE() << "timed out; output so far: " << output;
    return -1;
  }
};

std::string after(const std::string& line, const std::string& prefix) {
  return line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : std::string();
}

// The last "sent" L command in rig_log.csv and whether an OK for it came.
struct LastCommand {
  std::string sent;
  bool acked = false;
};
LastCommand last_light_command(const std::string& rig_log) {
  std::ifstream in(rig_log);
  std::string l;
  LastCommand lc;
  while (std::getline(in, l)) {
    std::stringstream ss(l);
    std::string t, kind, text;
    std::getline(ss, t, ',');
    std::getline(ss, kind, ',');
    std::getline(ss, text);
    if (kind == "sent" && text.rfind("L ", 0) == 0) {
      lc.sent = text;
      lc.acked = false;
    }
    if (kind == "received" && !lc.sent.empty()) {
      // "L 0 17" is answered "OK 0 17"
      if (text == "OK " + lc.sent.substr(2)) lc.acked = true;
    }
  }
  return lc;
}

TEST(Validate, FullRunOfRigDoorAgainstTheVirtualRigRotatesTheDoor) {
  TempDir d;
  const std::string rec_dir = d.path + "/rec";
  Proc rig({"virtual-rig", "rig-door", "--duration", "90", "--speed", "30", "--set", "controller.C=0.5", "--wait", "10"});
  ASSERT_TRUE(rig.wait_lines(2, 10)) << rig.output;
  const std::string port = after(rig.line(0), "serial ");
  const std::string tracker = after(rig.line(1), "tracker ");
  ASSERT_FALSE(port.empty()) << rig.output;
  ASSERT_EQ(tracker.rfind("tcp://127.0.0.1:", 0), 0u) << rig.output;

  Proc v({"validate", "rig-door", "--port", port, "--tracker", tracker, "--out", rec_dir, "--duration", "90", "--set",
          "controller.C=0.5"});
  ASSERT_EQ(v.wait(30), 0) << v.output;
  EXPECT_EQ(rig.wait(10), 0) << rig.output;
  EXPECT_NE(v.output.find("stopped "), std::string::npos) << v.output;
  EXPECT_NE(rig.output.find("done t_s=90.0"), std::string::npos) << rig.output;

  const Recording r = read_recording(rec_dir);
  ASSERT_GT(r.object.size(), 600u);  // ~10 Hz for 90 s, a few frames may be dropped
  std::set<int> ids;
  for (const auto& det : r.robots) ids.insert(det.id);
  EXPECT_EQ(ids.size(), 97u);
  const double turned = r.object.back().theta_rad - r.object.front().theta_rad;
  EXPECT_GT(turned, 0.15) << "door turned " << turned << " rad";
  ASSERT_GE(r.lights.size(), 2u);
  EXPECT_EQ(r.lights.back().mask, 0u);
  bool some_on = false;
  for (const auto& c : r.lights) some_on |= c.mask != 0;
  EXPECT_TRUE(some_on);
  EXPECT_DOUBLE_EQ(r.rig.robot_radius_m, 0.0165);
  const LastCommand lc = last_light_command(rec_dir + "/rig_log.csv");
  EXPECT_EQ(lc.sent.rfind("L 0 ", 0), 0u) << lc.sent;
  EXPECT_TRUE(lc.acked);
  EXPECT_TRUE(std::filesystem::exists(rec_dir + "/loop.csv"));
}

// An in-process rig for the stop tests: the fake firmware and a tracker server fed by a
// VirtualTable that follows the fake's mask, at 20 frames per second in real time.
struct InProcessRig {
  TempDir dir;
  FakeFirmware fw;
  TrackerServer server;
  std::atomic<bool> publishing{true}, quit{false};
  std::thread thread;

  InProcessRig() : fw(opts(dir.path)) {
    thread = std::thread([this] {
      VirtualTable table(load_scenario("rig-door"));
      const int per_frame = 3;  // 1/20 s at dt = 1/60 s
      auto next = Clock::now();
      while (!quit.load()) {
        for (int k = 0; k < per_frame; ++k) table.step(fw.mask());
        if (publishing.load()) server.publish(table.frame());
        next += 50ms;
        std::this_thread::sleep_until(next);
      }
    });
  }
  ~InProcessRig() {
    quit = true;
    thread.join();
  }
  static FakeFirmwareOptions opts(const std::string& d) {
    FakeFirmwareOptions o;
    o.link_path = d + "/rig";
    return o;
  }
  // Waits (bounded) until the host switched some light on.
  bool wait_lit(double timeout_s) {
    const auto t0 = Clock::now();
    while (Clock::now() - t0 < std::chrono::duration<double>(timeout_s)) {
      if (fw.mask() != 0) return true;
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }
};

class ValidateSignal : public ::testing::TestWithParam<int> {};

TEST_P(ValidateSignal, StopsWithTheLightsOffAndWritesTheRecording) {
  const int sig = GetParam();
  InProcessRig rig;
  const std::string rec_dir = rig.dir.path + "/rec";
  Proc v({"validate", "rig-door", "--port", rig.fw.path(), "--tracker", rig.server.spec(), "--out", rec_dir});
  ASSERT_TRUE(rig.wait_lit(5)) << v.output;
  std::this_thread::sleep_for(300ms);
  ASSERT_NE(rig.fw.mask(), 0);
  ::kill(v.pid, sig);
  const auto t_kill = Clock::now();
  EXPECT_EQ(v.wait(5), 128 + sig) << v.output;
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t_kill).count(), 2.0);  // typically ~0.1 s
  EXPECT_EQ(rig.fw.mask(), 0);
  EXPECT_EQ(rig.fw.mask_history().back().mask, 0);
  EXPECT_EQ(rig.fw.timeouts(), 0);  // switched off by the host, not by the firmware's watchdog
  EXPECT_NE(v.output.find("stopped signal"), std::string::npos) << v.output;
  const Recording r = read_recording(rec_dir);
  EXPECT_FALSE(r.robots.empty());
  EXPECT_EQ(r.lights.back().mask, 0u);
  const LastCommand lc = last_light_command(rec_dir + "/rig_log.csv");
  EXPECT_EQ(lc.sent.rfind("L 0 ", 0), 0u) << lc.sent;
  EXPECT_TRUE(lc.acked);
}

INSTANTIATE_TEST_SUITE_P(Signals, ValidateSignal, ::testing::Values(SIGINT, SIGTERM));

TEST(Validate, TrackerSilenceStopsWithTheLightsOff) {
  InProcessRig rig;
  const std::string rec_dir = rig.dir.path + "/rec";
  Proc v({"validate", "rig-door", "--port", rig.fw.path(), "--tracker", rig.server.spec(), "--out", rec_dir,
          "--tracker-timeout", "0.5"});
  ASSERT_TRUE(rig.wait_lit(5)) << v.output;
  rig.publishing = false;  // the camera stops; its socket stays open
  const auto t_silent = Clock::now();
  EXPECT_EQ(v.wait(5), 3) << v.output;
  const double took = std::chrono::duration<double>(Clock::now() - t_silent).count();
  EXPECT_GT(took, 0.4);
  EXPECT_LT(took, 2.5);  // 0.5 s plus the loop's 50 ms poll; slack for a loaded CI machine
  EXPECT_EQ(rig.fw.mask(), 0);
  EXPECT_EQ(rig.fw.timeouts(), 0);
  EXPECT_NE(v.output.find("stopped tracker-silent"), std::string::npos) << v.output;
  EXPECT_NO_THROW(read_recording(rec_dir));
}

TEST(Validate, MalformedTrackerLinesAreSkippedAndCounted) {
  TempDir d;
  FakeFirmwareOptions fo;
  fo.link_path = d.path + "/rig";
  FakeFirmware fw(fo);
  // 20 frames of the rig-door start, with three malformed lines among them.
  VirtualTable table(load_scenario("rig-door"));
  std::string text = "t_s,id,x_m,y_m\n";
  for (int f = 0; f < 20; ++f) {
    for (int k = 0; k < 6; ++k) table.step(0x40);
    text += format_tracker_frame(table.frame());
    if (f == 3) text += "not,a,line\n";
    if (f == 8) text += std::to_string(table.time_s()) + ",7,0.5\n";
    if (f == 12) text += std::to_string(table.time_s()) + ",7,nan,0.5\n";
  }
  const std::string file = d.path + "/tracker.csv";
  std::ofstream(file) << text;
  const std::string rec_dir = d.path + "/rec";
  Proc v({"validate", "rig-door", "--port", fw.path(), "--tracker", file, "--out", rec_dir});
  ASSERT_EQ(v.wait(10), 0) << v.output;
  EXPECT_NE(v.output.find("stopped end-of-stream"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("frames=20 malformed=3"), std::string::npos) << v.output;
  const Recording r = read_recording(rec_dir);
  EXPECT_EQ(r.robots.size(), 20u * 97u);
  EXPECT_EQ(r.object.size(), 20u);
  EXPECT_EQ(fw.mask(), 0);
}

TEST(Validate, UsageErrorsExit2WithAMessage) {
  TempDir d;
  Proc v({"validate", "rig-door", "--port", d.path + "/nope", "--tracker", d.path + "/none.csv", "--out", d.path + "/r"});
  EXPECT_EQ(v.wait(10), 2) << v.output;
  EXPECT_NE(v.output.find("error"), std::string::npos) << v.output;
  EXPECT_FALSE(std::filesystem::exists(d.path + "/r"));
  Proc w({"virtual-rig", "door"});  // not a kilobot scenario
  EXPECT_EQ(w.wait(10), 2) << w.output;
  EXPECT_NE(w.output.find("physics.input"), std::string::npos) << w.output;
}

}  // namespace
}  // namespace gs::hardware
