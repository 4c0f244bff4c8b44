/* SPDX-License-Identifier: MIT */
/* The light rig's line protocol: parsing commands and formatting replies.
 *
 * Why it exists: the same code must run on the ATmega328P (the firmware), on the host (the fake
 * firmware that the transport's tests talk to, and the firmware_commands fuzz target), so that the protocol has
 * one definition. It is plain C99 with no allocation, no stdio and no libc beyond <stdint.h> and
 * <stddef.h>, so it compiles with avr-gcc and with the host compiler alike.
 *
 * Protocol (115200 8N1, ASCII, one command in flight; lines end in LF, a CR before it is ignored):
 *   L <mask> <seq>   set the lights; mask 0..255 decimal or 0x hex, bit 0 = N, 1 = NE, 2 = E,
 *                    3 = SE, 4 = S, 5 = SW, 6 = W, 7 = NW; seq 0..4294967295   -> OK <mask> <seq>
 *   P <seq>          ping                                                      -> PONG <seq>
 *   Q                query                                                     -> STATE <mask>
 *   anything else                                                              -> ERR <reason>
 * Unsolicited lines from the firmware: READY globalswarm-lights <version> (after every reset) and
 * TIMEOUT (once, when no valid command came for GSL_TIMEOUT_MS and the lights were forced off).
 * Masks in replies are decimal. */
#ifndef GS_HARDWARE_FIRMWARE_PROTOCOL_H
#define GS_HARDWARE_FIRMWARE_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GSL_FIRMWARE_VERSION "1.0.0"
#define GSL_READY_PREFIX "READY globalswarm-lights"
/* Longest accepted command line, without the line end ("L 0x000000ff 4294967295" is 23). */
#define GSL_MAX_LINE 40
/* Longest reply, with its LF and terminating NUL ("OK 255 4294967295\n"). */
#define GSL_MAX_REPLY 48
/* Silence after which the firmware switches every light off. */
#define GSL_TIMEOUT_MS 1000u

typedef enum {
  GSL_CMD_LIGHTS = 0, /* L <mask> <seq> */
  GSL_CMD_PING = 1,   /* P <seq> */
  GSL_CMD_QUERY = 2,  /* Q */
  GSL_CMD_INVALID = 3 /* anything else; `error` says why */
} gsl_kind;

typedef struct {
  gsl_kind kind;
  uint8_t mask;
  uint32_t seq;
  const char* error; /* static string, set when kind == GSL_CMD_INVALID */
} gsl_command;

/* Parses one line (without its LF; a trailing CR is tolerated). Returns 1 for a valid command,
 * 0 for an invalid one (out->kind = GSL_CMD_INVALID, out->error set). Never reads past len. */
int gsl_parse_line(const char* line, size_t len, gsl_command* out);

/* Applies a parsed command to the light state and writes the reply line, with its LF, into out
 * (cap >= GSL_MAX_REPLY). Returns the reply's length. *mask is changed only by a valid L. */
size_t gsl_respond(const gsl_command* cmd, uint8_t* mask, char* out, size_t cap);

/* Formats the unsolicited lines. Return their length (with LF). */
size_t gsl_format_ready(char* out, size_t cap);
size_t gsl_format_timeout(char* out, size_t cap);

/* Assembles bytes into lines with a bound on their length. A line longer than GSL_MAX_LINE is
 * reported once, when its LF arrives, as an overflow (the bytes in between are dropped). */
typedef struct {
  char buf[GSL_MAX_LINE + 2]; /* the line, its CR if any, NUL */
  uint8_t len;
  uint8_t overflow; /* the current line has exceeded GSL_MAX_LINE */
  uint8_t done;     /* the last byte ended a line; the next byte starts a new one */
} gsl_linebuf;

typedef enum {
  GSL_FEED_MORE = 0,    /* no line yet */
  GSL_FEED_LINE = 1,    /* a line is ready in buf[0..len) (NUL-terminated) */
  GSL_FEED_TOO_LONG = 2 /* a line ended that was too long; it was dropped */
} gsl_feed_result;

void gsl_linebuf_init(gsl_linebuf* lb);
/* Feeds one byte. After GSL_FEED_LINE or GSL_FEED_TOO_LONG the next byte starts a new line. */
gsl_feed_result gsl_linebuf_feed(gsl_linebuf* lb, char c);

#ifdef __cplusplus
}
#endif

#endif
