// SPDX-License-Identifier: MIT
// gs::Error: the one exception type for bad input and failed operations.
//
// Why it exists: every user-facing failure (a malformed scenario, a log with a missing column,
// an unplugged port) must reach the command line as one clear message that names the file,
// the line and the field, and must end the process with a non-zero exit code, never a crash.
// Throw gs::Error (or use gs::input_error) at the point that knows the file and line; the CLI's
// main() catches it, prints "globalswarm: error: <what>" and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace gs {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Formats "FILE:LINE: field 'FIELD': MESSAGE" (LINE and FIELD are left out when 0 / empty).
std::string input_location(const std::string& file, long line, const std::string& field);

/// Throws gs::Error("FILE:LINE: field 'FIELD': MESSAGE").
[[noreturn]] void input_error(const std::string& file, long line, const std::string& field, const std::string& message);

}  // namespace gs
