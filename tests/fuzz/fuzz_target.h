// SPDX-License-Identifier: MIT
// The fuzz targets' entry points, one per parser, each `int NAME(const uint8_t*, size_t)`.
//
// Why it exists: the same entry runs under libFuzzer (build-fuzz/, clang, GS_FUZZ=ON, where
// libfuzzer_main.cpp wraps ONE entry as LLVMFuzzerTestOneInput) and in the normal test suite
// (fuzz_replay_test.cpp, any compiler), which replays every seed in corpus/<name>/ and every
// input that once crashed in regressions/<name>/ through it. An entry returns 0 when the input
// was handled: accepted, or rejected with gs::Error (the one exception for bad input). Any other
// exception, a failed GS_FUZZ_CHECK, a crash or a sanitizer report is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gs::fuzz {

/// A property that must hold for every input; throws (libFuzzer: an uncaught exception aborts).
struct CheckFailed : std::logic_error {
  using std::logic_error::logic_error;
};
#define GS_FUZZ_CHECK(cond, what)                                                                                     \
  do {                                                                                                                \
    if (!(cond)) throw ::gs::fuzz::CheckFailed(std::string(__FILE__ ":") + std::to_string(__LINE__) + ": " + (what)); \
  } while (0)

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A private scratch folder for targets whose parser reads files (made once per process, in
/// /dev/shm when it exists); `file(name)` is a path inside it.
class Scratch {
 public:
  static Scratch& get();
  const std::string& dir() const { return dir_; }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }
  /// Writes `bytes` to file(name) (plain write: the parser, not the writer, is under test).
  std::string write(const std::string& name, std::string_view bytes) const;
  /// Removes file(name) if it exists.
  void remove(const std::string& name) const;

 private:
  Scratch();
  std::string dir_;
};

int scenario_toml(const std::uint8_t* data, std::size_t size);
int sweep_toml(const std::uint8_t* data, std::size_t size);
int figure_toml(const std::uint8_t* data, std::size_t size);
int recording_csv(const std::uint8_t* data, std::size_t size);
int tracker_lines(const std::uint8_t* data, std::size_t size);
int rig_replies(const std::uint8_t* data, std::size_t size);
int firmware_commands(const std::uint8_t* data, std::size_t size);
int png_reader(const std::uint8_t* data, std::size_t size);

}  // namespace gs::fuzz
