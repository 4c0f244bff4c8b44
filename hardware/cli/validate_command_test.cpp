// SPDX-License-Identifier: MIT
// `globalswarm validate` and `globalswarm virtual-rig` as processes: the closed loop end to end,
// stops on signals and tracker silence with the lights off, malformed tracker lines.
//
// The tests run beside others on a loaded 2-core machine: every wait is bounded generously (many
// times the nominal time, so that only a hang fails it), and what a stop must respect is read from
// validate's own clock in its rig_log.csv and loop.csv, not timed from here.
#include <gtest/gtest.h>
#include <signal.h>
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
#include "hardware/cli/test_process.h"
#include "hardware/fake_firmware.h"
#include "hardware/tracker_server.h"
#include "hardware/virtual_table.h"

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

// The globalswarm binary under test, as a child process (test_process.h: every wait is bounded).
struct Proc : TestProcess {
  explicit Proc(std::vector<std::string> args) : TestProcess(GS_BINARY, std::move(args)) {}
};

std::string after(const std::string& line, const std::string& prefix) {
  return line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : std::string();
}

// The last "sent" L command in rig_log.csv, when it was sent (validate's clock, s) and whether
// an OK for it came.
struct LastCommand {
  std::string sent;
  double sent_s = 0;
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
      lc.sent_s = std::stod(t);
      lc.acked = false;
    }
    if (kind == "received" && !lc.sent.empty()) {
      // "L 0 17" is answered "OK 0 17"
      if (text == "OK " + lc.sent.substr(2)) lc.acked = true;
    }
  }
  return lc;
}

// When the last frame in loop.csv was complete (validate's clock, s; its received_s column).
double last_frame_received_s(const std::string& loop_csv) {
  std::ifstream in(loop_csv);
  std::string l, last;
  std::getline(in, l);  // header: frame_t_s,received_s,...
  while (std::getline(in, l))
    if (!l.empty()) last = l;
  std::stringstream ss(last);
  std::string frame_t, received;
  std::getline(ss, frame_t, ',');
  std::getline(ss, received, ',');
  return received.empty() ? NAN : std::stod(received);
}

TEST(Validate, FullRunOfRigDoorAgainstTheVirtualRigRotatesTheDoor) {
  TempDir d;
  const std::string rec_dir = d.path + "/rec";
  Proc rig({"virtual-rig", "rig-door", "--duration", "90", "--speed", "30", "--set", "controller.torque.C=0.5",
            "--wait", "60"});
  ASSERT_TRUE(rig.wait_lines(2, 60)) << rig.output();
  const std::string port = after(rig.line(0), "serial ");
  const std::string tracker = after(rig.line(1), "tracker ");
  ASSERT_FALSE(port.empty()) << rig.output();
  ASSERT_EQ(tracker.rfind("tcp://127.0.0.1:", 0), 0u) << rig.output();

  Proc v({"validate", "rig-door", "--port", port, "--tracker", tracker, "--out", rec_dir, "--duration", "90", "--set",
          "controller.torque.C=0.5"});
  ASSERT_EQ(v.wait(120), 0) << v.output();  // nominally 3 s: 90 simulated seconds at 30x
  EXPECT_EQ(rig.wait(60), 0) << rig.output();
  EXPECT_NE(v.output().find("stopped "), std::string::npos) << v.output();
  EXPECT_NE(rig.output().find("done t_s=90.0"), std::string::npos) << rig.output();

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

TEST(Validate, RunsAgainstTheVirtualRigThroughAFifo) {
  TempDir d;
  const std::string fifo = d.path + "/camera.fifo";
  const std::string rec_dir = d.path + "/rec";
  Proc rig({"virtual-rig", "rig-door", "--duration", "20", "--speed", "20", "--set", "controller.torque.C=0.5",
            "--wait", "60", "--tracker-fifo", fifo});
  ASSERT_TRUE(rig.wait_lines(2, 60)) << rig.output();
  const std::string port = after(rig.line(0), "serial ");
  ASSERT_FALSE(port.empty()) << rig.output();
  ASSERT_EQ(rig.line(1), "tracker " + fifo) << rig.output();
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));

  Proc v({"validate", "rig-door", "--port", port, "--tracker", fifo, "--out", rec_dir, "--set",
          "controller.torque.C=0.5"});
  ASSERT_EQ(v.wait(120), 0) << v.output();  // nominally 1 s: 20 simulated seconds at 20x
  EXPECT_EQ(rig.wait(60), 0) << rig.output();
  // The rig closed its end after 20 simulated seconds: the validate run ended with the stream.
  EXPECT_NE(v.output().find("stopped end-of-stream"), std::string::npos) << v.output();
  EXPECT_NE(v.output().find("malformed=0"), std::string::npos) << v.output();
  EXPECT_NE(rig.output().find("done t_s=20.0"), std::string::npos) << rig.output();
  EXPECT_FALSE(std::filesystem::exists(fifo));  // the rig made it, so it removed it

  const Recording r = read_recording(rec_dir);
  EXPECT_GT(r.object.size(), 150u);  // 10 Hz for 20 s, a few frames may be dropped
  std::set<int> ids;
  for (const auto& det : r.robots) ids.insert(det.id);
  EXPECT_EQ(ids.size(), 97u);
  bool some_on = false;
  for (const auto& c : r.lights) some_on |= c.mask != 0;
  EXPECT_TRUE(some_on);
  EXPECT_EQ(r.lights.back().mask, 0u);
  const LastCommand lc = last_light_command(rec_dir + "/rig_log.csv");
  EXPECT_EQ(lc.sent.rfind("L 0 ", 0), 0u) << lc.sent;
  EXPECT_TRUE(lc.acked);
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
  // A tracker timeout far beyond the test's length: a stalled camera thread must not stop it first.
  Proc v({"validate", "rig-door", "--port", rig.fw.path(), "--tracker", rig.server.spec(), "--out", rec_dir,
          "--tracker-timeout", "300"});
  ASSERT_TRUE(rig.wait_lit(30)) << v.output();
  std::this_thread::sleep_for(300ms);
  ASSERT_NE(rig.fw.mask(), 0);
  ::kill(v.pid(), sig);
  // Nominally 0.1 s; a validate that ignored the signal would run on for rig-door's 150 s.
  EXPECT_EQ(v.wait(60), 128 + sig) << v.output();
  EXPECT_EQ(rig.fw.mask(), 0);
  EXPECT_EQ(rig.fw.mask_history().back().mask, 0);
  EXPECT_EQ(rig.fw.timeouts(), 0);  // switched off by the host, not by the firmware's watchdog
  EXPECT_NE(v.output().find("stopped signal"), std::string::npos) << v.output();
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
          "--tracker-timeout", "1"});
  ASSERT_TRUE(rig.wait_lit(30)) << v.output();
  rig.publishing = false;                  // the camera stops; its socket stays open
  EXPECT_EQ(v.wait(60), 3) << v.output();  // nominally 1 s
  EXPECT_EQ(rig.fw.mask(), 0);
  EXPECT_EQ(rig.fw.timeouts(), 0);
  EXPECT_NE(v.output().find("stopped tracker-silent"), std::string::npos) << v.output();
  EXPECT_NO_THROW(read_recording(rec_dir));
  // By validate's own clock: the final L 0 went out after the last frame plus the timeout, and
  // long before the generous bound.
  const double last_frame_s = last_frame_received_s(rec_dir + "/loop.csv");
  const LastCommand lc = last_light_command(rec_dir + "/rig_log.csv");
  ASSERT_EQ(lc.sent.rfind("L 0 ", 0), 0u) << lc.sent;
  EXPECT_GT(lc.sent_s - last_frame_s, 0.999);  // both written to the microsecond
  EXPECT_LT(lc.sent_s - last_frame_s, 30.0);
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
  ASSERT_EQ(v.wait(60), 0) << v.output();
  EXPECT_NE(v.output().find("stopped end-of-stream"), std::string::npos) << v.output();
  EXPECT_NE(v.output().find("frames=20 malformed=3"), std::string::npos) << v.output();
  const Recording r = read_recording(rec_dir);
  EXPECT_EQ(r.robots.size(), 20u * 97u);
  EXPECT_EQ(r.object.size(), 20u);
  EXPECT_EQ(fw.mask(), 0);
}

// A swarm the loop sees frozen (every frame the same positions, as from a frozen tracker) keeps
// the first light (NE) lit for 100 s, while the scenario simulated for as long switches between NE
// and E from about 70 s on: the summary ends with the warning. A moving swarm gives none.
TEST(Validate, LightsThatNeverChangeWhileTheControllerShouldSwitchThemEndWithAWarning) {
  TempDir d;
  FakeFirmwareOptions fo;
  fo.link_path = d.path + "/rig";
  FakeFirmware fw(fo);
  auto run = [&](bool frozen, const std::string& name, std::string& out) {
    VirtualTable table(load_scenario("kilobot"));
    const TrackerFrame first = table.frame();
    std::string text = "t_s,id,x_m,y_m\n";
    for (int f = 0; f < 1000; ++f) {  // 100 s at 10 Hz
      for (int k = 0; k < 6; ++k) table.step(0x04);
      TrackerFrame fr = frozen ? first : table.frame();
      fr.t_s = table.time_s();
      text += format_tracker_frame(fr);
    }
    const std::string file = d.path + "/" + name + ".csv";
    std::ofstream(file) << text;
    Proc v({"validate", "kilobot", "--port", fw.path(), "--tracker", file, "--out", d.path + "/" + name, "--duration",
            "200"});
    const int code = v.wait(60);
    out = v.output();
    return code;
  };
  std::string frozen, moving;
  ASSERT_EQ(run(true, "frozen", frozen), 0) << frozen;
  EXPECT_NE(frozen.find("stopped end-of-stream"), std::string::npos) << frozen;
  EXPECT_NE(frozen.find("light_changes=1 "), std::string::npos) << frozen;  // switched on once
  const auto w = frozen.find("warning: the lights never changed in 99.9 s of tracker time (1000 frames, 0 missing)");
  ASSERT_NE(w, std::string::npos) << frozen;
  EXPECT_NE(frozen.find("switches them", w), std::string::npos) << frozen;
  EXPECT_EQ(fw.mask(), 0);
  ASSERT_EQ(run(false, "moving", moving), 0) << moving;
  EXPECT_EQ(moving.find("warning:"), std::string::npos) << moving;
}

TEST(Validate, UsageErrorsExit2WithAMessage) {
  TempDir d;
  Proc v(
      {"validate", "rig-door", "--port", d.path + "/nope", "--tracker", d.path + "/none.csv", "--out", d.path + "/r"});
  EXPECT_EQ(v.wait(60), 2) << v.output();
  EXPECT_NE(v.output().find("error"), std::string::npos) << v.output();
  EXPECT_FALSE(std::filesystem::exists(d.path + "/r"));
  Proc w({"virtual-rig", "door"});  // not a kilobot scenario
  EXPECT_EQ(w.wait(60), 2) << w.output();
  EXPECT_NE(w.output().find("physics.input"), std::string::npos) << w.output();
}

}  // namespace
}  // namespace gs::hardware
