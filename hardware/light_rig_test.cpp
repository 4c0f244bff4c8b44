// SPDX-License-Identifier: MIT
// The serial driver against the fake firmware on a pseudo-terminal: acknowledgements, retries,
// keep-alive, reconnection, the firmware's timeout, lights off on exit. Every wait is bounded.
#include "hardware/light_rig.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/error.h"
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

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Waits (bounded) until pred() holds; returns the seconds it took, or -1.
template <class Pred>
double wait_until(Pred pred, double timeout_s) {
  const auto t0 = Clock::now();
  while (since(t0) < timeout_s) {
    if (pred()) return since(t0);
    std::this_thread::sleep_for(2ms);
  }
  return pred() ? since(t0) : -1;
}

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/gs-hw-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

struct EventLog {
  std::mutex mu;
  std::vector<RigEvent> events;
  std::function<void(const RigEvent&)> sink() {
    return [this](const RigEvent& e) {
      std::lock_guard<std::mutex> lk(mu);
      events.push_back(e);
    };
  }
  std::vector<RigEvent> copy() {
    std::lock_guard<std::mutex> lk(mu);
    return events;
  }
  int count(RigEvent::Kind k) {
    int n = 0;
    for (const auto& e : copy()) n += e.kind == k;
    return n;
  }
};

LightRigOptions fast_options(EventLog* log = nullptr) {
  LightRigOptions o;
  o.ready_wait_s = 0.5;
  o.ack_timeout_s = 0.05;
  o.reconnect_timeout_s = 2.0;
  if (log) o.on_event = log->sink();
  return o;
}

TEST(LightRig, SyncsOnReadyAndSetsAndQueriesTheMask) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  LightRig rig(fw.path(), fast_options(&log));
  EXPECT_EQ(rig.ready_line(), "READY globalswarm-lights 1.0.0");
  EXPECT_TRUE(rig.connected());
  rig.set_mask(0x05);
  EXPECT_EQ(fw.mask(), 0x05);  // acknowledged means applied
  EXPECT_EQ(rig.query(), 0x05);
  rig.ping();
  rig.set_mask(0xA0);
  EXPECT_EQ(fw.mask(), 0xA0);
  EXPECT_EQ(rig.query(), 0xA0);
  // Every line went through the log, with non-decreasing timestamps.
  auto ev = log.copy();
  ASSERT_GE(ev.size(), 8u);
  for (std::size_t i = 1; i < ev.size(); ++i) EXPECT_GE(ev[i].t_s, ev[i - 1].t_s);
  bool saw_ok = false;
  for (const auto& e : ev) saw_ok |= e.kind == RigEvent::Kind::kReceived && e.text.rfind("OK 5 ", 0) == 0;
  EXPECT_TRUE(saw_ok);
  EXPECT_EQ(fw.invalid_commands(), 0);
}

TEST(LightRig, PingsABoardThatDidNotReset) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig", false));
  auto o = fast_options();
  o.ready_wait_s = 0.2;
  const auto t0 = Clock::now();
  LightRig rig(fw.path(), o);
  EXPECT_LT(since(t0), 0.5);
  EXPECT_EQ(rig.ready_line(), "");
  rig.set_mask(0x11);
  EXPECT_EQ(fw.mask(), 0x11);
  auto lines = fw.received_lines();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front().rfind("P ", 0), 0u);
}

TEST(LightRig, RetriesWhenAnAcknowledgementIsLost) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  auto o = fast_options(&log);
  o.keepalive_period_s = 0;  // count only our own commands
  LightRig rig(fw.path(), o);
  fw.drop_replies(2);
  rig.set_mask(0x03);
  EXPECT_EQ(fw.mask(), 0x03);
  EXPECT_EQ(rig.stats().retries, 2);
  EXPECT_EQ(log.count(RigEvent::Kind::kAckTimeout), 2);
  // Three L lines with three different sequence numbers reached the firmware.
  int l_lines = 0;
  for (const auto& l : fw.received_lines()) l_lines += l.rfind("L 3 ", 0) == 0;
  EXPECT_EQ(l_lines, 3);
}

TEST(LightRig, KeepAliveHoldsTheLightsPastTheFirmwareTimeout) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  LightRig rig(fw.path(), fast_options(&log));
  rig.set_mask(0x10);
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(fw.mask(), 0x10);
  EXPECT_EQ(fw.timeouts(), 0);
  EXPECT_GE(rig.stats().keepalives, 7);  // every 0.1 s
  // No gap longer than 0.2 s between two commands sent.
  double prev = -1, worst = 0;
  for (const auto& e : log.copy())
    if (e.kind == RigEvent::Kind::kSent) {
      if (prev >= 0) worst = std::max(worst, e.t_s - prev);
      prev = e.t_s;
    }
  EXPECT_LE(worst, 0.2);
  std::printf("[ figure ] longest gap between commands: %.3f s\n", worst);
}

TEST(LightRig, ReconnectsAfterThePortVanishesAndRestoresTheMask) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  LightRig rig(fw.path(), fast_options(&log));
  rig.set_mask(0x22);
  fw.vanish();  // unplugged: the fake's mask is 0 now
  EXPECT_GE(wait_until([&] { return !rig.connected(); }, 1.0), 0);
  std::this_thread::sleep_for(200ms);
  fw.reappear();  // a new /dev/pts/N behind the same name, booted with everything off
  const double t = wait_until([&] { return fw.mask() == 0x22; }, 3.0);
  ASSERT_GE(t, 0) << "mask not restored";
  EXPECT_TRUE(rig.connected());
  EXPECT_GE(rig.stats().reconnects, 1);
  EXPECT_GE(log.count(RigEvent::Kind::kDisconnected), 1);
  EXPECT_GE(log.count(RigEvent::Kind::kConnected), 2);
  std::printf("[ figure ] re-plug -> mask restored in %.3f s\n", t);
  rig.set_mask(0x01);
  EXPECT_EQ(fw.mask(), 0x01);
}

TEST(LightRig, ACommandFailsCleanlyWhenThePortStaysAway) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  auto o = fast_options();
  o.reconnect_timeout_s = 0.4;
  o.keepalive_period_s = 0;
  LightRig rig(fw.path(), o);
  fw.vanish();
  const auto t0 = Clock::now();
  EXPECT_THROW(rig.set_mask(0x01), gs::Error);
  EXPECT_LT(since(t0), 2.0);
}

TEST(LightRig, AHostThatDiesLeavesTheLightsOffWithinOneSecond) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  LightRig rig(fw.path(), fast_options());
  rig.set_mask(0xff);
  std::this_thread::sleep_for(300ms);
  ASSERT_EQ(fw.mask(), 0xff);
  rig.abandon();  // no more keep-alives, no L 0
  const auto t0 = Clock::now();
  const double t = wait_until([&] { return fw.mask() == 0; }, 2.0);
  ASSERT_GE(t, 0);
  EXPECT_GT(t, 0.7);   // the keep-alive had just been sent: ~1 s minus < 0.1 s
  EXPECT_LE(t, 1.15);  // 1 s after the last keep-alive, plus scheduling slack
  EXPECT_EQ(fw.timeouts(), 1);
  (void)t0;
  std::printf("[ figure ] host gone -> lights off after %.3f s\n", t);
}

TEST(LightRig, SwitchesTheLightsOffWhenDestroyed) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  {
    LightRig rig(fw.path(), fast_options());
    rig.set_mask(0x81);
    ASSERT_EQ(fw.mask(), 0x81);
  }
  EXPECT_EQ(fw.mask(), 0);  // at once, by command, not by the firmware's timeout
  EXPECT_EQ(fw.timeouts(), 0);
  auto lines = fw.received_lines();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("L 0 ", 0), 0u);
}

TEST(LightRig, SwitchesTheLightsOffWhenAnExceptionUnwinds) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  try {
    LightRig rig(fw.path(), fast_options());
    rig.set_mask(0x42);
    throw std::runtime_error("controller failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(fw.mask(), 0);
  EXPECT_EQ(fw.timeouts(), 0);
}

TEST(LightRig, OpensThePortExclusively) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  LightRig rig(fw.path(), fast_options());
  try {
    LightRig second(fw.path(), fast_options());
    FAIL() << "a second open succeeded";
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
  rig.set_mask(0x04);  // the first is unharmed
  EXPECT_EQ(fw.mask(), 0x04);
}

TEST(LightRig, MissingAndSilentPortsFailWithAClearMessage) {
  TempDir dir;
  try {
    LightRig rig(dir.path + "/nothing", fast_options());
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no such port"), std::string::npos) << e.what();
  }
  FakeFirmware fw(fake_at(dir.path + "/rig", false));
  fw.set_mute(true);
  auto o = fast_options();
  o.ready_wait_s = 0.3;
  const auto t0 = Clock::now();
  try {
    LightRig rig(fw.path(), o);
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not answer"), std::string::npos) << e.what();
  }
  EXPECT_LT(since(t0), 1.0);  // 0.3 s + 4 pings x 0.05 s
}

TEST(LightRig, ABoardThatAnswersPingsButNeverAcksLightsFailsFastWithoutReconnecting) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  auto o = fast_options(&log);
  o.reconnect_timeout_s = 5.0;  // re-opening would take this long; it must not be tried
  LightRig rig(fw.path(), o);
  rig.set_mask(0x01);  // a good board first
  fw.set_ignore_lights(true);
  const auto t0 = Clock::now();
  try {
    rig.set_mask(0x10);
    FAIL() << "no error";
  } catch (const gs::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'" + fw.path() + "'"), std::string::npos) << m;
    EXPECT_NE(m.find("answers pings (PONG) but does not acknowledge light commands"), std::string::npos) << m;
  }
  // 4 attempts x 0.05 s, a ping, one more attempt (plus a keep-alive that may hold the port).
  EXPECT_LT(since(t0), 1.0);
  EXPECT_EQ(rig.stats().reconnects, 0);
  EXPECT_EQ(fw.opens(), 1);
  EXPECT_GE(log.count(RigEvent::Kind::kError), 1);
  // The keep-alive stops sending L to it; the board still answers pings.
  std::this_thread::sleep_for(300ms);
  const auto n = fw.received_lines().size();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(fw.received_lines().size(), n);
  EXPECT_NO_THROW(rig.ping());
  // It comes good again: the next L is acknowledged and the keep-alive resumes.
  fw.set_ignore_lights(false);
  rig.set_mask(0x10);
  EXPECT_EQ(fw.mask(), 0x10);
  std::this_thread::sleep_for(300ms);
  EXPECT_GT(fw.received_lines().size(), n + 2);
}

TEST(LightRig, RestoresTheMaskAfterAFirmwareReset) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  LightRig rig(fw.path(), fast_options(&log));
  rig.set_mask(0x44);
  fw.reset();
  ASSERT_GE(wait_until([&] { return fw.mask() == 0; }, 0.5), 0);
  const double t = wait_until([&] { return fw.mask() == 0x44; }, 1.0);
  ASSERT_GE(t, 0);
  EXPECT_LT(t, 0.3);
  EXPECT_EQ(rig.stats().reconnects, 0);
  EXPECT_EQ(fw.timeouts(), 0);
  bool saw_ready = false;
  for (const auto& e : log.copy())
    saw_ready |= e.kind == RigEvent::Kind::kReceived && e.text.rfind("READY", 0) == 0 && e.t_s > 0;
  EXPECT_TRUE(saw_ready);
}

TEST(LightRig, RestoresTheMaskAfterAFirmwareTimeout) {
  // The firmware goes deaf for longer than its timeout (a stalled USB hub): it switches off
  // and says TIMEOUT; the driver must notice and switch the lights back on.
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  auto o = fast_options();
  o.ack_timeout_s = 0.2;
  o.retries = 10;  // 2.2 s of patience: no reconnect
  LightRig rig(fw.path(), o);
  rig.set_mask(0x0c);
  fw.set_mute(true);
  ASSERT_GE(wait_until([&] { return fw.timeouts() == 1; }, 2.0), 0);
  EXPECT_EQ(fw.mask(), 0);
  fw.set_mute(false);
  ASSERT_GE(wait_until([&] { return fw.mask() == 0x0c; }, 3.0), 0);
  EXPECT_EQ(rig.stats().reconnects, 0);
}

}  // namespace
}  // namespace gs::hardware
