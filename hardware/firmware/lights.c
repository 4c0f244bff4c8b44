/* SPDX-License-Identifier: MIT */
/* globalswarm-lights: Arduino Uno (ATmega328P, 16 MHz) firmware for the 8-light rig.
 *
 * Plain avr-libc C, no Arduino core: the ELF that simavr runs in the tests is byte for byte the
 * one that is flashed. Protocol: see protocol.h (115200 8N1, ASCII lines, one command in flight).
 *
 * Safety: the relays are switched off (pins driven to the off level) before the pins are made
 * outputs, so a light never flashes at boot; with no valid command for GSL_TIMEOUT_MS every light
 * is switched off and TIMEOUT is said once; the AVR watchdog (WDT_PERIOD) resets a hung firmware,
 * and the reset leaves the pins as inputs, which the relay board reads as off (pulled up). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>
#include <stdint.h>
#include <util/atomic.h>

#include "protocol.h"

/* ---------------------------------------------------------------------------------------------
 * Configuration: the Uno digital pin (2..13) of the relay that switches each light. The default
 * is the paper's rig: relay 1..8 = W, NW, N, NE, E, SE, S, SW on pins 9, 8, 5, 2, 7, 3, 6, 4. */
#define PIN_N 5
#define PIN_NE 2
#define PIN_E 7
#define PIN_SE 3
#define PIN_S 6
#define PIN_SW 4
#define PIN_W 9
#define PIN_NW 8
/* 1 when a LOW input switches a relay on (the usual relay shield, and the paper's rig). */
#define RELAY_ACTIVE_LOW 1
/* Hardware watchdog period (avr/wdt.h); the main loop resets it every pass. */
#define WDT_PERIOD WDTO_500MS
/* Serial rate: 115200 baud with U2X (UBRR = 16 at 16 MHz, +2.1 %). */
#define UART_UBRR 16
/* --------------------------------------------------------------------------------------------- */

#if !defined(F_CPU) || F_CPU != 16000000UL
#error "built for a 16 MHz Uno: pass -DF_CPU=16000000UL"
#endif
#define CHECK_PIN(p) ((p) >= 2 && (p) <= 13)
#if !(CHECK_PIN(PIN_N) && CHECK_PIN(PIN_NE) && CHECK_PIN(PIN_E) && CHECK_PIN(PIN_SE) && CHECK_PIN(PIN_S) && \
      CHECK_PIN(PIN_SW) && CHECK_PIN(PIN_W) && CHECK_PIN(PIN_NW))
#error "relay pins must be Uno digital pins 2..13 (0 and 1 are the serial port)"
#endif

/* Mask bit (N, NE, E, SE, S, SW, W, NW) -> Uno pin; D0..D7 are PORTD, D8..D13 PORTB. */
static const uint8_t kLightPin[8] = {PIN_N, PIN_NE, PIN_E, PIN_SE, PIN_S, PIN_SW, PIN_W, PIN_NW};

static volatile uint32_t g_ms;    /* milliseconds since boot (Timer0) */
static volatile uint8_t g_rx[64]; /* UART receive ring */
static volatile uint8_t g_rx_head, g_rx_tail;
uint8_t g_reset_cause __attribute__((section(".noinit")));

/* Runs before main (and before .data init) so that a watchdog reset does not loop: after a WDT
 * reset the chip keeps the watchdog enabled at its shortest period. */
void early_wdt_off(void) __attribute__((naked, used, section(".init3")));
void early_wdt_off(void) {
  g_reset_cause = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

ISR(TIMER0_COMPA_vect) { ++g_ms; }

ISR(USART_RX_vect) {
  uint8_t c = UDR0;
  uint8_t next = (uint8_t)((g_rx_head + 1u) & 63u);
  if (next != g_rx_tail) { /* when full, the byte is dropped; the line then fails to parse */
    g_rx[g_rx_head] = c;
    g_rx_head = next;
  }
}

static uint32_t now_ms(void) {
  uint32_t t;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { t = g_ms; }
  return t;
}

static int rx_pop(uint8_t* c) {
  if (g_rx_tail == g_rx_head) return 0;
  *c = g_rx[g_rx_tail];
  g_rx_tail = (uint8_t)((g_rx_tail + 1u) & 63u);
  return 1;
}

static void uart_put(const char* s, size_t n) {
  size_t i;
  for (i = 0; i < n; ++i) {
    while (!(UCSR0A & (1 << UDRE0))) {
    }
    UDR0 = (uint8_t)s[i];
  }
}

/* Port B and D bits that belong to the lights in `mask` (all lights when mask = 0xff). */
static void pin_bits(uint8_t mask, uint8_t* b, uint8_t* d) {
  uint8_t k;
  *b = 0;
  *d = 0;
  for (k = 0; k < 8; ++k) {
    if (!(mask & (1u << k))) continue;
    if (kLightPin[k] < 8) *d |= (uint8_t)(1u << kLightPin[k]);
    else *b |= (uint8_t)(1u << (kLightPin[k] - 8));
  }
}

/* Drives the relay pins for `mask` (bit set = light on), one write per port. */
static void lights_apply(uint8_t mask) {
  uint8_t all_b, all_d, on_b, on_d;
  pin_bits(0xff, &all_b, &all_d);
  pin_bits(mask, &on_b, &on_d);
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
#if RELAY_ACTIVE_LOW
    PORTB = (uint8_t)((PORTB | all_b) & (uint8_t)~on_b);
    PORTD = (uint8_t)((PORTD | all_d) & (uint8_t)~on_d);
#else
    PORTB = (uint8_t)((PORTB & (uint8_t)~all_b) | on_b);
    PORTD = (uint8_t)((PORTD & (uint8_t)~all_d) | on_d);
#endif
  }
}

static void lights_init(void) {
  uint8_t all_b, all_d;
  pin_bits(0xff, &all_b, &all_d);
  lights_apply(0); /* off level first (with DDR = 0 this enables pull-ups: still off) */
  DDRB |= all_b;   /* then outputs */
  DDRD |= all_d;
}

static void uart_init(void) {
  UCSR0A = (1 << U2X0); /* U2X before UBRR: the baud rate is fixed when UBRR0L is written */
  UBRR0H = 0;
  UBRR0L = UART_UBRR;
  UCSR0C = (1 << UCSZ01) | (1 << UCSZ00); /* 8N1 */
  UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);
}

static void timer_init(void) {
  TCCR0A = (1 << WGM01);              /* CTC */
  TCCR0B = (1 << CS01) | (1 << CS00); /* clk/64: 250 kHz */
  OCR0A = 249;                        /* 1 ms */
  TIMSK0 = (1 << OCIE0A);
}

int main(void) {
  gsl_linebuf lb;
  gsl_command cmd;
  char out[GSL_MAX_REPLY];
  uint8_t mask = 0, c;
  uint8_t timed_out = 0;
  uint32_t last_valid;
  size_t n;

  lights_init();
  uart_init();
  timer_init();
  gsl_linebuf_init(&lb);
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();
  wdt_enable(WDT_PERIOD);

  n = gsl_format_ready(out, sizeof out);
  uart_put(out, n);
  last_valid = now_ms();

  for (;;) {
    wdt_reset();
    while (rx_pop(&c)) {
      gsl_feed_result r = gsl_linebuf_feed(&lb, (char)c);
      if (r == GSL_FEED_MORE) continue;
      if (r == GSL_FEED_TOO_LONG) {
        cmd.kind = GSL_CMD_INVALID;
        cmd.error = "line too long";
      } else {
        gsl_parse_line(lb.buf, lb.len, &cmd);
      }
      n = gsl_respond(&cmd, &mask, out, sizeof out);
      if (cmd.kind != GSL_CMD_INVALID) {
        last_valid = now_ms();
        timed_out = 0;
      }
      if (cmd.kind == GSL_CMD_LIGHTS) lights_apply(mask); /* before the OK: an OK means it is on */
      uart_put(out, n);
      wdt_reset();
    }
    if (!timed_out && (uint32_t)(now_ms() - last_valid) >= GSL_TIMEOUT_MS) {
      mask = 0;
      lights_apply(0);
      timed_out = 1;
      n = gsl_format_timeout(out, sizeof out);
      uart_put(out, n);
    }
    /* Idle until the next interrupt (the 1 ms tick or a received byte). The check and the
     * sleep are atomic: sei takes effect after the next instruction, which is the sleep. */
    cli();
    if (g_rx_tail == g_rx_head) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
    }
    sei();
  }
}
