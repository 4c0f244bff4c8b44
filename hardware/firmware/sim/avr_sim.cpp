// SPDX-License-Identifier: MIT
#include "hardware/firmware/sim/avr_sim.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <thread>

#include "core/error.h"

extern "C" {
#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
}

namespace gs::hardware::sim {
namespace {

constexpr std::uint32_t kFrequencyHz = 16000000;
constexpr int kUcsr0b = 0xC1;  // data address of UCSR0B
constexpr int kRxen0 = 4;

// simavr's logger prints "Loaded N .text" on stdout; keep errors only, on stderr.
void quiet_logger(avr_t*, const int level, const char* fmt, va_list ap) {
  if (level <= LOG_ERROR) std::vfprintf(stderr, fmt, ap);
}

char port_of(int uno_pin) { return uno_pin < 8 ? 'D' : 'B'; }
int bit_of(int uno_pin) { return uno_pin < 8 ? uno_pin : uno_pin - 8; }

// simavr's sleep callback sleeps in wall-clock time; the firmware never sleeps, but be safe.
void no_sleep(avr_t*, avr_cycle_count_t) {}

}  // namespace

struct AvrSim::PinHook {
  AvrSim* self;
  int uno_pin;
};

AvrSim::AvrSim(const std::string& elf_path) {
  avr_global_logger_set(quiet_logger);
  elf_firmware_t fw;
  std::memset(&fw, 0, sizeof fw);
  if (elf_read_firmware(elf_path.c_str(), &fw) != 0)
    throw gs::Error("simavr: cannot read firmware ELF '" + elf_path + "'");
  avr_ = avr_make_mcu_by_name(fw.mmcu[0] ? fw.mmcu : "atmega328p");
  if (!avr_) throw gs::Error("simavr: no atmega328p core");
  avr_init(avr_);
  avr_load_firmware(avr_, &fw);
  if (!fw.frequency) avr_->frequency = kFrequencyHz;
  avr_->log = LOG_ERROR;
  avr_->sleep = no_sleep;

  std::uint32_t flags = 0;  // no POLL_SLEEP (usleep per poll), no STDIO echo
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), on_uart_out, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), on_xon, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), on_xoff, this);
  for (int pin : kReferencePins) {
    hooks_.push_back(std::make_unique<PinHook>(PinHook{this, pin}));
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port_of(pin)), bit_of(pin)), on_pin,
                            hooks_.back().get());
  }
}

AvrSim::~AvrSim() {
  if (avr_) {
    avr_terminate(avr_);
    std::free(avr_);
  }
}

double AvrSim::time_s() const { return double(avr_->cycle) / double(avr_->frequency); }

void AvrSim::on_uart_out(avr_irq_t*, std::uint32_t value, void* p) {
  auto* self = static_cast<AvrSim*>(p);
  char c = char(value & 0xff);
  if (self->bridge_fd_ >= 0) {
    ssize_t w;
    do w = ::write(self->bridge_fd_, &c, 1);
    while (w < 0 && errno == EINTR);
  }
  if (c == '\n') {
    if (self->partial_.rfind("READY ", 0) == 0) ++self->ready_count_;
    self->lines_.push_back(SimLine{self->partial_, self->time_s()});
    self->partial_.clear();
  } else if (self->partial_.size() < 4096) {
    self->partial_.push_back(c);
  }
}

void AvrSim::on_xon(avr_irq_t*, std::uint32_t, void* p) { static_cast<AvrSim*>(p)->xon_ = true; }
void AvrSim::on_xoff(avr_irq_t*, std::uint32_t value, void* p) {
  if (value) static_cast<AvrSim*>(p)->xon_ = false;
}
void AvrSim::on_pin(avr_irq_t*, std::uint32_t value, void* p) {
  auto* hook = static_cast<PinHook*>(p);
  hook->self->pin_events_.push_back(PinEvent{hook->self->time_s(), hook->uno_pin, int(value & 1)});
}

void AvrSim::send(std::string_view bytes) { tx_.insert(tx_.end(), bytes.begin(), bytes.end()); }

void AvrSim::step_feed() {
  // Bytes raised while RXEN0 is clear (during and just after a reset) are lost; XON is stale
  // after a reset, so gate on both.
  bool rxen = (avr_->data[kUcsr0b] >> kRxen0) & 1;
  while (xon_ && rxen && !tx_.empty()) {
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT), std::uint8_t(tx_.front()));
    tx_.pop_front();
  }
}

void AvrSim::run_for(double dt_s) {
  const avr_cycle_count_t end = avr_->cycle + avr_cycle_count_t(dt_s * avr_->frequency);
  while (avr_->cycle < end) {
    step_feed();
    int st = avr_run(avr_);
    if (st == cpu_Done || st == cpu_Crashed)
      throw gs::Error("simavr: the firmware stopped (state " + std::to_string(st) + ")");
  }
}

bool AvrSim::run_until_line(SimLine& out, double timeout_s) {
  const std::size_t before = lines_.size();
  const avr_cycle_count_t end = avr_->cycle + avr_cycle_count_t(timeout_s * avr_->frequency);
  while (avr_->cycle < end && lines_.size() == before) {
    step_feed();
    int st = avr_run(avr_);
    if (st == cpu_Done || st == cpu_Crashed) return false;
  }
  if (lines_.size() == before) return false;
  out = lines_[before];
  lines_.erase(lines_.begin() + long(before));
  return true;
}

std::vector<SimLine> AvrSim::take_lines() {
  std::vector<SimLine> out;
  out.swap(lines_);
  return out;
}

int AvrSim::pin_level(int uno_pin) const {
  avr_ioport_state_t s;
  std::memset(&s, 0, sizeof s);
  avr_ioctl(avr_, AVR_IOCTL_IOPORT_GETSTATE(port_of(uno_pin)), &s);
  const int b = bit_of(uno_pin);
  const bool output = (s.ddr >> b) & 1;
  if (output) return (s.port >> b) & 1;
  return 1;  // an input: the relay board's pull-up (or the AVR's) reads HIGH, relay off
}

std::uint8_t AvrSim::light_mask() const {
  std::uint8_t m = 0;
  for (int k = 0; k < 8; ++k)
    if (pin_level(kReferencePins[k]) == 0) m |= std::uint8_t(1u << k);
  return m;
}

bool AvrSim::all_relays_driven_off() const {
  for (int pin : kReferencePins) {
    avr_ioport_state_t s;
    std::memset(&s, 0, sizeof s);
    avr_ioctl(avr_, AVR_IOCTL_IOPORT_GETSTATE(port_of(pin)), &s);
    const int b = bit_of(pin);
    if (!((s.ddr >> b) & 1) || !((s.port >> b) & 1)) return false;
  }
  return true;
}

void AvrSim::hang() {
  // `rjmp .` (0xCFFF) at the top of the application flash, far past the program.
  const avr_flashaddr_t addr = 0x7000;
  avr_->flash[addr] = 0xFF;
  avr_->flash[addr + 1] = 0xCF;
  avr_->pc = addr;
}

void AvrSim::bridge(int fd, const std::atomic<bool>& stop) {
  bridge_fd_ = fd;
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);  // a closed slave must not block us
  const auto wall0 = std::chrono::steady_clock::now();
  const double sim0 = time_s();
  char buf[256];
  while (!stop.load(std::memory_order_relaxed)) {
    // Pull host bytes (non-blocking).
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
      ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0) send(std::string_view(buf, std::size_t(n)));
    }
    // Run ~1 ms of simulated time, then wait until wall-clock time catches up.
    run_for(0.001);
    bridged_mask_.store(light_mask());
    const double ahead =
        (time_s() - sim0) - std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
  }
  bridge_fd_ = -1;
}

}  // namespace gs::hardware::sim
