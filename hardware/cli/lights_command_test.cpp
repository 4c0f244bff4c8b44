// SPDX-License-Identifier: MIT
// `globalswarm lights` as a process, against the fake firmware in this test's process.
//
// The tests run beside others on a loaded 2-core machine: every wait is bounded generously (many
// times the nominal time, so that only a hang fails it), and a lower bound is asserted only where
// the child itself waits that long (its READY wait lies inside the time this process measures).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "hardware/cli/test_process.h"
#include "hardware/fake_firmware.h"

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

// The globalswarm binary under test, as a child process (test_process.h: every wait is bounded).
struct Proc : TestProcess {
  explicit Proc(std::vector<std::string> args) : TestProcess(GS_BINARY, std::move(args)) {}
};

TEST(LightsCommand, SetsHoldsAndSwitchesOff) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig"));
  Proc p({"lights", "--port", fw.path(), "--set", "N,E", "--hold", "1.3"});
  EXPECT_EQ(p.wait(60), 0) << p.output();
  EXPECT_NE(p.output().find("lights on: 0x05 N,E"), std::string::npos) << p.output();
  auto h = fw.mask_history();
  ASSERT_GE(h.size(), 3u);
  EXPECT_EQ(h[h.size() - 2].mask, 0x05);
  EXPECT_EQ(h.back().mask, 0x00);
  EXPECT_GE(h.back().t_s - h[h.size() - 2].t_s, 1.25);  // held past the 1 s firmware timeout (a lower bound)
  EXPECT_EQ(fw.timeouts(), 0);
  EXPECT_EQ(fw.mask(), 0);
}

TEST(LightsCommand, MaskOffAndQuery) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig", false));
  Proc a({"lights", "--port", fw.path(), "--mask", "0x90", "--hold", "0", "--ready-wait", "0.1"});
  EXPECT_EQ(a.wait(60), 0) << a.output();
  EXPECT_EQ(fw.mask(), 0);
  bool saw = false;
  for (auto& c : fw.mask_history()) saw |= c.mask == 0x90;
  EXPECT_TRUE(saw);
  Proc q({"lights", "--port", fw.path(), "--query", "--ready-wait", "0.1"});
  EXPECT_EQ(q.wait(60), 0) << q.output();
  EXPECT_NE(q.output().find("state 0x00"), std::string::npos) << q.output();
  Proc o({"lights", "--port", fw.path(), "--off", "--ready-wait", "0.1"});
  EXPECT_EQ(o.wait(60), 0) << o.output();
  EXPECT_NE(o.output().find("lights off"), std::string::npos);
}

TEST(LightsCommand, SigtermSwitchesTheLightsOff) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig"));
  Proc p({"lights", "--port", fw.path(), "--set", "SW"});
  const auto t0 = Clock::now();
  while (fw.mask() != 0x20 && Clock::now() - t0 < 30s) std::this_thread::sleep_for(5ms);
  ASSERT_EQ(fw.mask(), 0x20);
  std::this_thread::sleep_for(200ms);
  ::kill(p.pid(), SIGTERM);
  EXPECT_EQ(p.wait(60), 0) << p.output();  // without --hold it would stay on until a signal
  EXPECT_EQ(fw.mask(), 0);
  EXPECT_EQ(fw.timeouts(), 0);  // switched off by command, not by the firmware's timeout
  EXPECT_NE(p.output().find("signal 15"), std::string::npos) << p.output();
}

TEST(LightsCommand, AMissingPortFailsAtOnce) {
  Proc p({"lights", "--port", "/dev/does-not-exist-gs", "--set", "N", "--ready-wait", "10"});
  EXPECT_EQ(p.wait(60), 2);
  EXPECT_LT(p.seconds(), 10.0);  // nominally the start-up alone: neither READY nor pings are waited for
  EXPECT_NE(p.output().find("/dev/does-not-exist-gs"), std::string::npos) << p.output();
  EXPECT_NE(p.output().find("no such port"), std::string::npos) << p.output();
}

TEST(LightsCommand, ASilentPortFailsAfterTheReadyWaitAndPings) {
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig", false));
  fw.set_mute(true);
  Proc p({"lights", "--port", fw.path(), "--set", "N"});  // default 3 s READY wait, then 4 pings of 0.1 s
  EXPECT_EQ(p.wait(60), 2) << p.output();
  EXPECT_GT(p.seconds(), 3.0) << p.output();  // it did wait for READY first
  EXPECT_NE(p.output().find("does not answer"), std::string::npos) << p.output();
}

TEST(LightsCommand, APortThatAnswersPingsButNeverAcksLightsFailsAfterItsAttempts) {
  // A board without auto-reset (no READY: the full 3 s READY wait, then a ping) whose firmware
  // answers P with PONG but never acknowledges L: the slowest way to find out it is no good.
  TempDir d;
  FakeFirmware fw(fake_at(d.path + "/rig", false));
  fw.set_ignore_lights(true);
  Proc p({"lights", "--port", fw.path(), "--set", "N"});
  EXPECT_EQ(p.wait(60), 2) << p.output();     // nominally 3.7 s: it does not try to re-open the port
  EXPECT_GT(p.seconds(), 3.0) << p.output();  // it did wait for READY first
  EXPECT_NE(p.output().find(fw.path()), std::string::npos) << p.output();
  EXPECT_NE(p.output().find("does not acknowledge light commands"), std::string::npos) << p.output();
  EXPECT_EQ(fw.mask(), 0);
  EXPECT_EQ(fw.opens(), 1);  // refused at once, not re-opened
  bool pinged = false, asked = false;
  for (const auto& l : fw.received_lines()) {
    pinged |= l.rfind("P ", 0) == 0;
    asked |= l.rfind("L 1 ", 0) == 0;
  }
  EXPECT_TRUE(pinged);
  EXPECT_TRUE(asked);
}

TEST(LightsCommand, BadArgumentsAreRejected) {
  Proc a({"lights", "--port", "/dev/null", "--set", "N,UP"});
  EXPECT_EQ(a.wait(), 2);
  EXPECT_NE(a.output().find("'UP'"), std::string::npos) << a.output();
  Proc b({"lights", "--port", "/dev/null", "--mask", "300"});
  EXPECT_EQ(b.wait(), 2);
  EXPECT_NE(b.output().find("0..255"), std::string::npos) << b.output();
  Proc c({"lights", "--port", "/dev/null", "--off", "--query"});
  EXPECT_EQ(c.wait(), 2);
  EXPECT_NE(c.output().find("exactly one"), std::string::npos) << c.output();
  Proc e({"lights", "--port", "/dev/null", "--off"});
  EXPECT_EQ(e.wait(), 2);
  EXPECT_NE(e.output().find("not a serial port"), std::string::npos) << e.output();
}

}  // namespace
}  // namespace gs::hardware
