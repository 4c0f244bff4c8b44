// SPDX-License-Identifier: MIT
// The serial driver against the fake firmware on a pseudo-terminal: acknowledgements, retries,
// keep-alive, reconnection, the firmware's timeout, lights off on exit. Every wait is bounded.
//
// The tests run beside others on a loaded 2-core machine (sanitizer builds included), so a thread
// may be late by hundreds of milliseconds: they assert what happened and in which order (counts,
// the lines the board received, its mask history), and bound the waits generously (many times
// the nominal time) only so that a hang fails instead of stalling the run.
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
  o.ack_timeout_s = 0.25;  // the fake answers in well under 1 ms; this is for a loaded machine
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
  EXPECT_LT(since(t0), 10.0);  // nominally the 0.2 s READY wait and one ping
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
  EXPECT_GE(rig.stats().keepalives, 3);  // nominally 14, one every 0.1 s
  // No gap between two commands sent as long as the firmware's 1 s timeout (nominally 0.1 s).
  double prev = -1, worst = 0;
  for (const auto& e : log.copy())
    if (e.kind == RigEvent::Kind::kSent) {
      if (prev >= 0) worst = std::max(worst, e.t_s - prev);
      prev = e.t_s;
    }
  EXPECT_LT(worst, 1.0);
  std::printf("[ figure ] longest gap between commands: %.3f s\n", worst);
}

// The virtual rig in lock-step says so in its READY line: the driver then sends nothing but the
// caller's commands (each one answers a camera frame), and none for the keep-alive.
TEST(LightRig, ALockstepBoardGetsNoKeepAlive) {
  TempDir dir;
  auto fo = fake_at(dir.path + "/rig");
  fo.ready_note = "lockstep";
  fo.timeout_s = 30;  // the lock-step rig's board waits for its host
  FakeFirmware fw(fo);
  LightRig rig(fw.path(), fast_options());
  EXPECT_EQ(rig.ready_line(), "READY globalswarm-lights 1.0.0 lockstep");
  EXPECT_TRUE(rig.lockstep());
  rig.set_mask(0x10);
  rig.set_mask(0x10);
  std::this_thread::sleep_for(600ms);  // six keep-alive periods
  EXPECT_EQ(fw.valid_commands(), 2);
  EXPECT_EQ(rig.stats().keepalives, 0);
  EXPECT_EQ(fw.mask(), 0x10);
  // An ordinary board gets them.
  FakeFirmware plain(fake_at(dir.path + "/plain"));
  LightRig other(plain.path(), fast_options());
  EXPECT_FALSE(other.lockstep());
  other.set_mask(0x10);
  EXPECT_GE(wait_until([&] { return plain.valid_commands() >= 3; }, 30), 0.0);
}

TEST(LightRig, ReconnectsAfterThePortVanishesAndRestoresTheMask) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  LightRig rig(fw.path(), fast_options(&log));
  rig.set_mask(0x22);
  fw.vanish();  // unplugged: the fake's mask is 0 now
  EXPECT_GE(wait_until([&] { return !rig.connected(); }, 10.0), 0);
  std::this_thread::sleep_for(200ms);
  fw.reappear();  // a new /dev/pts/N behind the same name, booted with everything off
  const double t = wait_until([&] { return fw.mask() == 0x22; }, 20.0);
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
  EXPECT_LT(since(t0), 20.0);  // nominally 4 attempts of 0.25 s and the 0.4 s reconnect timeout
}

// A host that dies sends nothing more: the lights stay on until the firmware's own silence
// timeout (1 s after the last command) switches them off.
TEST(LightRig, AHostThatDiesLeavesTheLightsToTheFirmwareTimeout) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  LightRig rig(fw.path(), fast_options());
  rig.set_mask(0xff);
  std::this_thread::sleep_for(300ms);
  ASSERT_EQ(fw.mask(), 0xff);
  rig.abandon();  // no more keep-alives, no L 0
  const double t = wait_until([&] { return fw.mask() == 0; }, 20.0);
  ASSERT_GE(t, 0);
  // The fake counts the timeout just after it switched off: on a loaded machine the count may lag.
  wait_until([&] { return fw.timeouts() >= 1; }, 5.0);
  EXPECT_EQ(fw.timeouts(), 1);  // off by the firmware's timeout ...
  const auto lines = fw.received_lines();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("L 255 ", 0), 0u) << lines.back();  // ... not by a command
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
  EXPECT_LT(since(t0), 20.0);  // nominally 0.3 s + 4 pings x 0.25 s
}

TEST(LightRig, ABoardThatAnswersPingsButNeverAcksLightsFailsFastWithoutReconnecting) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  auto o = fast_options(&log);
  o.reconnect_timeout_s = 60.0;  // re-opening would take this long; it must not be tried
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
  // Nominally 4 attempts x 0.25 s, a ping, one more attempt (plus a keep-alive that may hold the
  // port): well under the reconnect timeout that trying to re-open the port would take.
  EXPECT_LT(since(t0), 30.0);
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
  // The ping and this L, then keep-alives again.
  EXPECT_GE(wait_until([&] { return fw.received_lines().size() > n + 2; }, 10.0), 0);
}

TEST(LightRig, RestoresTheMaskAfterAFirmwareReset) {
  TempDir dir;
  FakeFirmware fw(fake_at(dir.path + "/rig"));
  EventLog log;
  LightRig rig(fw.path(), fast_options(&log));
  rig.set_mask(0x44);
  const std::size_t before = fw.mask_history().size();
  fw.reset();
  // The reset switches the lights off; the driver switches them back on (from the mask history:
  // the off phase may be shorter than a poll of the test).
  auto off_then_restored = [&] {
    const auto h = fw.mask_history();
    bool off = false;
    for (std::size_t i = before; i < h.size(); ++i) {
      if (h[i].mask == 0) off = true;
      if (off && h[i].mask == 0x44) return true;
    }
    return false;
  };
  const double t = wait_until(off_then_restored, 10.0);
  ASSERT_GE(t, 0);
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
  o.retries = 50;  // 10 s of patience, where 1 s of silence is needed: no reconnect
  LightRig rig(fw.path(), o);
  rig.set_mask(0x0c);
  fw.set_mute(true);
  ASSERT_GE(wait_until([&] { return fw.timeouts() == 1; }, 8.0), 0);
  EXPECT_EQ(fw.mask(), 0);
  fw.set_mute(false);
  ASSERT_GE(wait_until([&] { return fw.mask() == 0x0c; }, 8.0), 0);
  EXPECT_EQ(rig.stats().reconnects, 0);
}

}  // namespace
}  // namespace gs::hardware
