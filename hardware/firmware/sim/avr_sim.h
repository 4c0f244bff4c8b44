// SPDX-License-Identifier: MIT
// AvrSim: the built firmware ELF running in simavr (libsimavr), for firmware-in-the-loop tests.
//
// Why it exists: the tests must exercise the very ELF that is flashed, with its UART, timer,
// watchdog and pins, without a board. AvrSim runs an ATmega328P at 16 MHz (the ELF carries no
// .mmcu section, on purpose), feeds bytes into UART0 with the model's XON/XOFF and RXEN gating,
// collects the firmware's output lines with simulated timestamps, and reads the relay pins.
// Two ways to drive it:
//  * in-process and deterministic: send(), run_for(), run_until_line() in simulated time;
//  * bridge(): a pseudo-terminal master, paced to wall-clock time, so that the host serial
//    driver can talk to the firmware as to a board.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

struct avr_t;
struct avr_irq_t;

namespace gs::hardware::sim {

/// The default pin map of the firmware, the paper's rig: mask bit (N, NE, E, SE, S, SW, W, NW)
/// -> Uno digital pin. Duplicated here on purpose: the tests check that the firmware follows it.
inline constexpr int kReferencePins[8] = {5, 2, 7, 3, 6, 4, 9, 8};

struct SimLine {
  std::string text;  // without the LF
  double t_s = 0;    // simulated time at which the LF was sent
};

struct PinEvent {
  double t_s = 0;
  int uno_pin = 0;
  int level = 0;  // 0 = LOW (relay on, active-low), 1 = HIGH
};

class AvrSim {
 public:
  /// Loads the ELF; throws gs::Error when it cannot be read.
  explicit AvrSim(const std::string& elf_path);
  ~AvrSim();
  AvrSim(const AvrSim&) = delete;
  AvrSim& operator=(const AvrSim&) = delete;

  /// Simulated time since power-on.
  double time_s() const;
  /// Queues bytes for the UART; they are fed as the firmware can take them.
  void send(std::string_view bytes);
  /// Runs for `dt_s` of simulated time.
  void run_for(double dt_s);
  /// Runs until a new output line arrives (returns it) or `timeout_s` of simulated time passes.
  bool run_until_line(SimLine& out, double timeout_s);
  /// Output lines received and not yet taken.
  std::vector<SimLine> take_lines();

  /// The lights that are on: bit k set when the relay pin of light k is an output driven LOW.
  std::uint8_t light_mask() const;
  /// True when every relay pin is an output driven HIGH (all off, actively).
  bool all_relays_driven_off() const;
  /// Level of an Uno digital pin as the relay board sees it (an input with pull-up reads 1).
  int pin_level(int uno_pin) const;
  /// Changes of the relay pins (the ioport IRQs), with simulated time.
  const std::vector<PinEvent>& pin_events() const { return pin_events_; }
  /// Number of firmware (re)starts seen: READY lines.
  int ready_count() const { return ready_count_; }

  /// Makes the firmware hang: jumps to a spin loop (`rjmp .`) that never resets the watchdog.
  void hang();

  /// Connects UART0 to a pseudo-terminal master fd and runs, paced to wall-clock time, until
  /// `stop` is set. Bytes read from the fd go to the UART; UART output is written to the fd.
  void bridge(int master_fd, const std::atomic<bool>& stop);
  /// light_mask() as of the bridge's last step; safe to read from another thread.
  std::uint8_t bridged_mask() const { return bridged_mask_.load(); }

 private:
  void step_feed();
  static void on_uart_out(::avr_irq_t* irq, std::uint32_t value, void* self);
  static void on_xon(::avr_irq_t* irq, std::uint32_t value, void* self);
  static void on_xoff(::avr_irq_t* irq, std::uint32_t value, void* self);
  static void on_pin(::avr_irq_t* irq, std::uint32_t value, void* self);

  avr_t* avr_ = nullptr;
  std::deque<char> tx_;
  std::string partial_;
  std::vector<SimLine> lines_;
  std::vector<PinEvent> pin_events_;
  bool xon_ = false;
  int ready_count_ = 0;
  int bridge_fd_ = -1;
  std::atomic<std::uint8_t> bridged_mask_{0};
  struct PinHook;
  std::vector<std::unique_ptr<PinHook>> hooks_;
};

}  // namespace gs::hardware::sim
