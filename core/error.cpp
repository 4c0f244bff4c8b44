// SPDX-License-Identifier: MIT
#include "core/error.h"

#include <fmt/format.h>

namespace gs {

std::string input_location(const std::string& file, long line, const std::string& field) {
  std::string s = fmt::format("{}:", file.empty() ? "<input>" : file);
  if (line > 0) s += fmt::format("{}:", line);
  if (!field.empty()) s += fmt::format(" field '{}':", field);
  return s;
}

void input_error(const std::string& file, long line, const std::string& field, const std::string& message) {
  throw Error(input_location(file, line, field) + " " + message);
}

}  // namespace gs
