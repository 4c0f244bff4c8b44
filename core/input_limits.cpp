// SPDX-License-Identifier: MIT
#include "core/input_limits.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.h"

namespace gs {

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open: " + std::strerror(errno));
  // Read at most max_bytes + 1: a sparse 1 GB file, a FIFO or /dev/zero is refused after that.
  std::string text;
  std::size_t chunk = 64 * 1024;
  while (in && text.size() <= max_bytes) {
    const std::size_t old = text.size();
    const std::size_t want = std::min(chunk, max_bytes + 1 - old);
    text.resize(old + want);
    in.read(text.data() + old, std::streamsize(want));
    text.resize(old + std::size_t(in.gcount()));
  }
  if (in.bad()) throw Error(path + ": read failed");
  if (text.size() > max_bytes)
    throw Error(fmt::format("{}: larger than the {} byte limit for this kind of file; refused before reading it", path,
                            max_bytes));
  const auto nul = text.find('\0');
  if (nul != std::string::npos) {
    const long line = 1 + long(std::count(text.begin(), text.begin() + long(nul), '\n'));
    throw Error(input_location(path, line, "") + " binary data (NUL byte) in a text file");
  }
  return text;
}

}  // namespace gs
