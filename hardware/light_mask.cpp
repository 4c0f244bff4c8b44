// SPDX-License-Identifier: MIT
#include "hardware/light_mask.h"

#include <cctype>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace gs::hardware {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

}  // namespace

std::uint8_t parse_light_names(std::string_view list) {
  std::uint8_t mask = 0;
  if (trim(list).empty()) return 0;
  std::size_t pos = 0;
  for (;;) {
    std::size_t comma = list.find(',', pos);
    std::string_view tok = trim(list.substr(pos, comma == std::string_view::npos ? list.npos : comma - pos));
    int found = -1;
    for (int k = 0; k < 8; ++k)
      if (iequal(tok, kLightNames[std::size_t(k)])) found = k;
    if (found < 0) throw gs::Error("light '" + std::string(tok) + "' is not one of N, NE, E, SE, S, SW, W, NW");
    mask = std::uint8_t(mask | (1u << found));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return mask;
}

std::uint8_t parse_mask_value(std::string_view text) {
  std::string_view s = trim(text);
  unsigned v = 0;
  bool ok = !s.empty();
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  }
  for (char c : s) {
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (base == 16 && c >= 'a' && c <= 'f') d = c - 'a' + 10;
    else if (base == 16 && c >= 'A' && c <= 'F') d = c - 'A' + 10;
    if (d < 0) {
      ok = false;
      break;
    }
    v = v * unsigned(base) + unsigned(d);
    if (v > 255) {
      ok = false;
      break;
    }
  }
  if (!ok || s.empty()) throw gs::Error("mask '" + std::string(text) + "' is not 0..255 (decimal or 0x hex)");
  return std::uint8_t(v);
}

std::string light_names(std::uint8_t mask) {
  std::string out;
  for (int k = 0; k < 8; ++k)
    if (mask & (1u << k)) {
      if (!out.empty()) out += ',';
      out += kLightNames[std::size_t(k)];
    }
  return out;
}

std::array<double, 2> light_direction(int k) {
  const double a = std::numbers::pi / 2 - k * std::numbers::pi / 4;
  return {std::cos(a), std::sin(a)};
}

int nearest_light(double ux, double uy) {
  // angle measured clockwise from north, in units of 45 degrees
  const double a = std::atan2(ux, uy) / (std::numbers::pi / 4);
  int k = int(std::lround(a));
  return ((k % 8) + 8) % 8;
}

}  // namespace gs::hardware
