// SPDX-License-Identifier: MIT
// TOML text for values we write (resolved scenarios, calibrations): doubles in shortest
// round-trip form that TOML reads back as floats, bit for bit, and quoted strings.
#pragma once

#include <fmt/format.h>

#include <string>

namespace gs {

/// Shortest round-trip text of x, with ".0" added where it would otherwise read as an integer.
inline std::string toml_double(double x) {
  std::string t = fmt::format("{}", x);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

/// A TOML basic string: quotes, backslashes and newlines escaped.
inline std::string toml_string(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    if (ch == '\n') {
      o += "\\n";
      continue;
    }
    o += ch;
  }
  return o + "\"";
}

}  // namespace gs
