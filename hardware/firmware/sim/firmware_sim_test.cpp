// SPDX-License-Identifier: MIT
// Firmware-in-the-loop: the built ELF in simavr. When the firmware was not built (no AVR
// toolchain), the capability "simavr" is missing (tests/capability.h): skipped (exit 77), or
// failed under GS_REQUIRE_ALL=1. All times are simulated, so the results are deterministic.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "hardware/firmware/sim/avr_sim.h"
#include "hardware/light_rig.h"
#include "tests/capability.h"

#ifndef GS_FIRMWARE_ELF
#error "GS_FIRMWARE_ELF must name the built firmware"
#endif

namespace gs::hardware::sim {
namespace {

const char* kElf = GS_FIRMWARE_ELF;

// Sends a line and returns the reply (the next output line), or "<none>".
std::string ask(AvrSim& sim, const std::string& line, double timeout_s = 0.05) {
  sim.send(line + "\n");
  SimLine out;
  if (!sim.run_until_line(out, timeout_s)) return "<none>";
  return out.text;
}

struct Booted : ::testing::Test {
  AvrSim sim{kElf};
  void SetUp() override {
    SimLine l;
    ASSERT_TRUE(sim.run_until_line(l, 0.1));
    ASSERT_EQ(l.text, "READY globalswarm-lights 1.0.0");
  }
};

TEST(FirmwareBoot, ReadyWithEveryRelayOffAndNoGlitch) {
  AvrSim sim(kElf);
  SimLine l;
  ASSERT_TRUE(sim.run_until_line(l, 0.1));
  EXPECT_EQ(l.text, "READY globalswarm-lights 1.0.0");
  EXPECT_LT(l.t_s, 0.01);  // measured 2-3 ms
  EXPECT_TRUE(sim.all_relays_driven_off());
  EXPECT_EQ(sim.light_mask(), 0);
  // The off level is set before the pins become outputs: no relay pin ever went LOW.
  ASSERT_FALSE(sim.pin_events().empty());
  for (const auto& e : sim.pin_events()) EXPECT_EQ(e.level, 1) << "pin " << e.uno_pin << " at " << e.t_s;
  std::printf("[ figure ] READY after %.2f ms simulated\n", l.t_s * 1e3);
}

TEST_F(Booted, EachLightDrivesItsReferencePin) {
  // Relay 1..8 = W, NW, N, NE, E, SE, S, SW on Uno pins 9, 8, 5, 2, 7, 3, 6, 4.
  const int expected_pin[8] = {5, 2, 7, 3, 6, 4, 9, 8};
  for (int k = 0; k < 8; ++k) {
    const int mask = 1 << k;
    EXPECT_EQ(ask(sim, "L " + std::to_string(mask) + " " + std::to_string(100 + k)),
              "OK " + std::to_string(mask) + " " + std::to_string(100 + k));
    EXPECT_EQ(sim.light_mask(), mask);
    for (int pin : kReferencePins) EXPECT_EQ(sim.pin_level(pin), pin == expected_pin[k] ? 0 : 1) << k;
  }
}

TEST_F(Booted, CommandsAndReplies) {
  EXPECT_EQ(ask(sim, "P 2"), "PONG 2");
  EXPECT_EQ(ask(sim, "L 0x05 1"), "OK 5 1");  // N + E
  EXPECT_EQ(sim.light_mask(), 0x05);
  EXPECT_EQ(sim.pin_level(5), 0);  // N
  EXPECT_EQ(sim.pin_level(7), 0);  // E
  EXPECT_EQ(sim.pin_level(2), 1);  // NE
  EXPECT_EQ(ask(sim, "Q"), "STATE 5");
  EXPECT_EQ(ask(sim, "L 255 4294967295\r"), "OK 255 4294967295");
  EXPECT_EQ(sim.light_mask(), 0xff);
  EXPECT_EQ(ask(sim, "Q"), "STATE 255");
  EXPECT_EQ(ask(sim, "L 0 3"), "OK 0 3");
  EXPECT_TRUE(sim.all_relays_driven_off());
}

TEST_F(Booted, MalformedLinesAreRejectedAndChangeNothing) {
  ASSERT_EQ(ask(sim, "L 0x81 1"), "OK 129 1");
  const std::pair<const char*, const char*> cases[] = {
      {"L 256 2", "ERR bad mask"},
      {"L 5", "ERR missing seq"},
      {"L", "ERR missing mask"},
      {"L 0x1ff 2", "ERR bad mask"},
      {"L -1 2", "ERR bad mask"},
      {"L 5 x", "ERR bad seq"},
      {"L 5 4294967296", "ERR bad seq"},
      {"L 5 1 9", "ERR trailing characters"},
      {"X", "ERR unknown command"},
      {"l 5 1", "ERR unknown command"},
      {"", "ERR empty line"},
      {"Q 1", "ERR trailing characters"},
      {"P", "ERR missing seq"},
  };
  for (const auto& [line, reply] : cases) {
    EXPECT_EQ(ask(sim, line), reply) << line;
    EXPECT_EQ(sim.light_mask(), 0x81) << line;
  }
  EXPECT_EQ(ask(sim, std::string(100, 'L')), "ERR line too long");
  EXPECT_EQ(ask(sim, std::string("L 1\x01 2")), "ERR bad character");
  EXPECT_EQ(sim.light_mask(), 0x81);
  EXPECT_EQ(ask(sim, "P 9"), "PONG 9");  // still in sync after all of that
}

// Long phases avoid NE and SE: their pins (D2, D3) are INT0/INT1, and simavr polls a LOW level
// there every few cycles, which makes the idle firmware simulate ~50x slower (measured).
TEST_F(Booted, SilenceSwitchesOffAfterOneSecondAndSaysTimeoutOnce) {
  ASSERT_EQ(ask(sim, "L 0x11 1"), "OK 17 1");
  // Keep-alives every 0.5 s hold the lights for 2 s.
  for (int i = 0; i < 4; ++i) {
    sim.run_for(0.5);
    ASSERT_EQ(ask(sim, "P " + std::to_string(10 + i)), "PONG " + std::to_string(10 + i));
    ASSERT_EQ(sim.light_mask(), 0x11) << i;
  }
  const double last = sim.time_s();
  SimLine l;
  ASSERT_TRUE(sim.run_until_line(l, 1.5));
  EXPECT_EQ(l.text, "TIMEOUT");
  EXPECT_NEAR(l.t_s - last, 1.0, 0.005);
  EXPECT_EQ(sim.light_mask(), 0);
  EXPECT_TRUE(sim.all_relays_driven_off());
  std::printf("[ figure ] last command -> TIMEOUT %.4f s simulated\n", l.t_s - last);
  // Once: 1.5 more silent seconds say nothing.
  sim.run_for(1.5);
  EXPECT_TRUE(sim.take_lines().empty());
}

TEST_F(Booted, InvalidLinesDoNotKeepTheLightsOn) {
  ASSERT_EQ(ask(sim, "L 0x10 1"), "OK 16 1");
  const double t0 = sim.time_s();
  for (int i = 0; i < 5; ++i) {
    sim.run_for(0.3);
    sim.send("garbage\n");
  }
  sim.run_for(0.05);
  // 1.5 s of garbage: the timeout fired at ~1 s.
  bool saw_timeout = false;
  for (const auto& l : sim.take_lines())
    if (l.text == "TIMEOUT") {
      saw_timeout = true;
      EXPECT_NEAR(l.t_s - t0, 1.0, 0.01);
    }
  EXPECT_TRUE(saw_timeout);
  EXPECT_EQ(sim.light_mask(), 0);
}

TEST_F(Booted, WatchdogResetsAHungFirmware) {
  ASSERT_EQ(ask(sim, "L 0xc5 1"), "OK 197 1");
  sim.hang();
  const double t0 = sim.time_s();
  SimLine l;
  ASSERT_TRUE(sim.run_until_line(l, 1.0));
  EXPECT_EQ(l.text, "READY globalswarm-lights 1.0.0");
  EXPECT_GT(l.t_s - t0, 0.4);  // WDTO_500MS, nominal 0.512 s
  EXPECT_LT(l.t_s - t0, 0.65);
  EXPECT_EQ(sim.ready_count(), 2);
  EXPECT_TRUE(sim.all_relays_driven_off());
  std::printf("[ figure ] hang -> READY after watchdog reset %.3f s simulated\n", l.t_s - t0);
  sim.run_for(0.01);
  EXPECT_EQ(ask(sim, "L 0x40 2"), "OK 64 2");
  EXPECT_EQ(sim.light_mask(), 0x40);
  EXPECT_EQ(sim.pin_level(9), 0);  // W
}

TEST_F(Booted, BurstOfRequestResponseCommands) {
  int answered = 0;
  for (int i = 0; i < 200; ++i) {
    const int m = i & 0xf5;  // not NE/SE, see above
    if (ask(sim, "L " + std::to_string(m) + " " + std::to_string(i)) ==
        "OK " + std::to_string(m) + " " + std::to_string(i))
      ++answered;
  }
  EXPECT_EQ(answered, 200);
}

// The host driver (LightRig over termios) against the firmware, through a pseudo-terminal
// whose master is the simulated UART0, paced to wall-clock time.
TEST(FirmwareWithDriver, LightRigDrivesTheSimulatedFirmware) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  auto wait_mask = [&](const AvrSim& s, std::uint8_t m, double timeout_s) {
    const auto t0 = Clock::now();
    while (since(t0) < timeout_s) {
      if (s.bridged_mask() == m) return since(t0);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return s.bridged_mask() == m ? since(t0) : -1.0;
  };
  int master = -1, slave = -1;
  char name[128] = {0};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  termios t{};
  ::tcgetattr(slave, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(slave, TCSANOW, &t);
  ::close(slave);

  AvrSim sim(kElf);
  std::atomic<bool> stop{false};
  std::thread runner([&] { sim.bridge(master, stop); });
  struct Join {
    std::atomic<bool>& stop;
    std::thread& t;
    int fd;
    ~Join() {
      stop = true;
      t.join();
      ::close(fd);
    }
  } join{stop, runner, master};

  LightRigOptions o;
  o.ready_wait_s = 0.5;
  o.ack_timeout_s = 0.1;
  std::mutex events_mu;
  std::vector<std::string> received;  // lines the second host received
  {
    LightRig rig(name, o);
    rig.set_mask(0x05);
    EXPECT_GE(wait_mask(sim, 0x05, 10.0), 0);  // nominally at once: OK comes after the relays switched
    EXPECT_EQ(rig.query(), 0x05);
    // Round trip of acknowledged L commands through the simulated UART at 115200 baud.
    const int n = 50;
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) rig.set_mask(std::uint8_t(0x40 | (i & 1)));
    std::printf("[ figure ] L -> OK round trip via simavr: %.2f ms mean over %d\n", since(t0) / n * 1e3, n);
    EXPECT_EQ(rig.stats().retries, 0);
    rig.set_mask(0x81);
    // Held past the 1 s firmware timeout by the keep-alive.
    const auto hold = Clock::now();
    bool held = true;
    while (since(hold) < 1.5) {
      held &= sim.bridged_mask() == 0x81;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(held);
    // The host dies: the firmware's own timeout switches off, 1 s of simulated time after the
    // last keep-alive. The relays are still on when the host has gone (nothing was sent), and go
    // off later; the bound is generous because the bridge's pacing lags on a loaded machine.
    rig.abandon();
    EXPECT_EQ(sim.bridged_mask(), 0x81);
    const double off = wait_mask(sim, 0x00, 20.0);
    ASSERT_GE(off, 0);
    std::printf("[ figure ] host gone -> relays off after %.3f s wall (simavr)\n", off);
  }
  {
    LightRigOptions o2 = o;
    o2.on_event = [&](const RigEvent& e) {
      std::lock_guard<std::mutex> lk(events_mu);
      received.push_back(e.kind == RigEvent::Kind::kReceived ? e.text : std::string());
    };
    LightRig rig(name, o2);  // a new host on the same port
    rig.set_mask(0x10);
    EXPECT_GE(wait_mask(sim, 0x10, 10.0), 0);
  }  // destroyed: L 0, acknowledged by the firmware (so not left to its timeout)
  {
    std::lock_guard<std::mutex> lk(events_mu);
    bool acked_off = false;
    for (const auto& l : received) acked_off |= l.rfind("OK 0 ", 0) == 0;
    EXPECT_TRUE(acked_off);
  }
  EXPECT_GE(wait_mask(sim, 0x00, 10.0), 0);
}

}  // namespace
}  // namespace gs::hardware::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  gs::tests::require_capability("simavr", [] {
    if (std::filesystem::exists(gs::hardware::sim::kElf)) return std::string();
    return std::string("firmware ELF ") + gs::hardware::sim::kElf + " not built (Debian gcc-avr avr-libc)";
  });
  return RUN_ALL_TESTS();
}
