/* SPDX-License-Identifier: MIT */
/* The light rig's line protocol (see protocol.h). No stdio: printf is large on the AVR. */
#include "protocol.h"

static int is_space(char c) { return c == ' ' || c == '\t'; }

/* Skips blanks; returns the new position. */
static size_t skip_space(const char* s, size_t i, size_t n) {
  while (i < n && is_space(s[i])) ++i;
  return i;
}

/* Length of the token at i (up to the next blank or the end). */
static size_t token_len(const char* s, size_t i, size_t n) {
  size_t j = i;
  while (j < n && !is_space(s[j])) ++j;
  return j - i;
}

static int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/* Parses a mask token: decimal 0..255 or 0x/0X followed by hex digits, value <= 255. */
static int parse_mask(const char* s, size_t n, uint8_t* out) {
  uint16_t v = 0;
  size_t i = 0;
  if (n == 0) return 0;
  if (n > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    for (i = 2; i < n; ++i) {
      int d = hex_digit(s[i]);
      if (d < 0) return 0;
      v = (uint16_t)(v * 16u + (uint16_t)d);
      if (v > 255u) return 0;
    }
  } else {
    for (i = 0; i < n; ++i) {
      if (s[i] < '0' || s[i] > '9') return 0;
      v = (uint16_t)(v * 10u + (uint16_t)(s[i] - '0'));
      if (v > 255u) return 0;
    }
  }
  *out = (uint8_t)v;
  return 1;
}

/* Parses a decimal sequence number 0..4294967295. */
static int parse_seq(const char* s, size_t n, uint32_t* out) {
  uint32_t v = 0;
  size_t i;
  if (n == 0 || n > 10) return 0;
  for (i = 0; i < n; ++i) {
    uint32_t d;
    if (s[i] < '0' || s[i] > '9') return 0;
    d = (uint32_t)(s[i] - '0');
    if (v > (4294967295u - d) / 10u) return 0;
    v = v * 10u + d;
  }
  *out = v;
  return 1;
}

static int invalid(gsl_command* out, const char* why) {
  out->kind = GSL_CMD_INVALID;
  out->error = why;
  return 0;
}

int gsl_parse_line(const char* s, size_t n, gsl_command* out) {
  size_t i, t;
  char op;
  out->kind = GSL_CMD_INVALID;
  out->mask = 0;
  out->seq = 0;
  out->error = 0;
  if (n > 0 && s[n - 1] == '\r') --n;
  for (i = 0; i < n; ++i)
    if ((unsigned char)s[i] < 0x20 && s[i] != '\t') return invalid(out, "bad character");
    else if ((unsigned char)s[i] >= 0x7f) return invalid(out, "bad character");
  i = skip_space(s, 0, n);
  if (i == n) return invalid(out, "empty line");
  t = token_len(s, i, n);
  if (t != 1) return invalid(out, "unknown command");
  op = s[i];
  i = skip_space(s, i + 1, n);
  switch (op) {
    case 'L':
      t = token_len(s, i, n);
      if (t == 0) return invalid(out, "missing mask");
      if (!parse_mask(s + i, t, &out->mask)) return invalid(out, "bad mask");
      i = skip_space(s, i + t, n);
      t = token_len(s, i, n);
      if (t == 0) return invalid(out, "missing seq");
      if (!parse_seq(s + i, t, &out->seq)) return invalid(out, "bad seq");
      i = skip_space(s, i + t, n);
      if (i != n) return invalid(out, "trailing characters");
      out->kind = GSL_CMD_LIGHTS;
      return 1;
    case 'P':
      t = token_len(s, i, n);
      if (t == 0) return invalid(out, "missing seq");
      if (!parse_seq(s + i, t, &out->seq)) return invalid(out, "bad seq");
      i = skip_space(s, i + t, n);
      if (i != n) return invalid(out, "trailing characters");
      out->kind = GSL_CMD_PING;
      return 1;
    case 'Q':
      if (i != n) return invalid(out, "trailing characters");
      out->kind = GSL_CMD_QUERY;
      return 1;
    default:
      return invalid(out, "unknown command");
  }
}

/* Appends a NUL-terminated string; returns the new length (stops at cap - 1). */
static size_t put_str(char* out, size_t pos, size_t cap, const char* s) {
  while (*s && pos + 1 < cap) out[pos++] = *s++;
  out[pos] = '\0';
  return pos;
}

static size_t put_u32(char* out, size_t pos, size_t cap, uint32_t v) {
  char tmp[11];
  int k = 0;
  do {
    tmp[k++] = (char)('0' + (v % 10u));
    v /= 10u;
  } while (v);
  while (k > 0 && pos + 1 < cap) out[pos++] = tmp[--k];
  out[pos] = '\0';
  return pos;
}

size_t gsl_respond(const gsl_command* cmd, uint8_t* mask, char* out, size_t cap) {
  size_t n = 0;
  if (cap == 0) return 0;
  out[0] = '\0';
  switch (cmd->kind) {
    case GSL_CMD_LIGHTS:
      *mask = cmd->mask;
      n = put_str(out, n, cap, "OK ");
      n = put_u32(out, n, cap, cmd->mask);
      n = put_str(out, n, cap, " ");
      n = put_u32(out, n, cap, cmd->seq);
      break;
    case GSL_CMD_PING:
      n = put_str(out, n, cap, "PONG ");
      n = put_u32(out, n, cap, cmd->seq);
      break;
    case GSL_CMD_QUERY:
      n = put_str(out, n, cap, "STATE ");
      n = put_u32(out, n, cap, *mask);
      break;
    default:
      n = put_str(out, n, cap, "ERR ");
      n = put_str(out, n, cap, cmd->error ? cmd->error : "invalid");
      break;
  }
  return put_str(out, n, cap, "\n");
}

size_t gsl_format_ready(char* out, size_t cap) {
  size_t n = put_str(out, 0, cap, GSL_READY_PREFIX " " GSL_FIRMWARE_VERSION "\n");
  return n;
}

size_t gsl_format_timeout(char* out, size_t cap) { return put_str(out, 0, cap, "TIMEOUT\n"); }

void gsl_linebuf_init(gsl_linebuf* lb) {
  lb->len = 0;
  lb->overflow = 0;
  lb->done = 0;
  lb->buf[0] = '\0';
}

gsl_feed_result gsl_linebuf_feed(gsl_linebuf* lb, char c) {
  if (lb->done) gsl_linebuf_init(lb);
  if (c == '\n') {
    lb->done = 1;
    if (lb->len > 0 && lb->buf[lb->len - 1] == '\r') --lb->len; /* CRLF */
    if (lb->len > GSL_MAX_LINE) lb->overflow = 1;
    lb->buf[lb->len] = '\0';
    return lb->overflow ? GSL_FEED_TOO_LONG : GSL_FEED_LINE;
  }
  if (lb->overflow) return GSL_FEED_MORE;
  /* One byte beyond GSL_MAX_LINE is kept so that a CR before the LF still fits. */
  if (lb->len < GSL_MAX_LINE + 1) lb->buf[lb->len++] = c;
  else lb->overflow = 1;
  return GSL_FEED_MORE;
}
