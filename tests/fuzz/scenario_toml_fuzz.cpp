// SPDX-License-Identifier: MIT
// Scenario TOML through the real loader and validator (core/scenario_io.cpp).
// Input: a scenario file; lines after a line "%%" are --set KEY=VALUE overrides, one per line.
// Property: an accepted scenario survives to_toml -> load_scenario_text unchanged (the header's
// promise, "bit for bit"), so the writer and the reader agree on every value that gets through,
// and its to_toml loads without a warning (it holds only what the scenario reads, in current keys).
#include <string>
#include <vector>

#include "core/error.h"
#include "core/scenario.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {

int scenario_toml(const std::uint8_t* data, std::size_t size) {
  std::string text(as_text(data, size));
  std::vector<std::string> overrides;
  if (auto sep = text.find("\n%%\n"); sep != std::string::npos) {
    std::string rest = text.substr(sep + 4);
    text.resize(sep + 1);
    for (std::size_t a = 0; a <= rest.size();) {
      std::size_t b = rest.find('\n', a);
      if (b == std::string::npos) b = rest.size();
      if (b > a) overrides.push_back(rest.substr(a, b - a));
      a = b + 1;
    }
  }
  Scenario s;
  ScenarioWarnings warnings;  // old keys and unread settings are fine in the input
  try {
    s = load_scenario_text(text, "fuzz.toml", overrides, &warnings);
  } catch (const gs::Error&) {
    return 0;  // rejected with a message: fine
  }
  const std::string once = to_toml(s);
  Scenario again;
  ScenarioWarnings again_warnings;
  try {
    again = load_scenario_text(once, "fuzz-roundtrip.toml", {}, &again_warnings);
  } catch (const gs::Error& e) {
    GS_FUZZ_CHECK(false, std::string("an accepted scenario's to_toml() is rejected: ") + e.what());
  }
  GS_FUZZ_CHECK(to_toml(again) == once, "to_toml(load(to_toml(s))) != to_toml(s)");
  GS_FUZZ_CHECK(again_warnings.empty(), "to_toml(s) loads with a warning: " +
                                            (again_warnings.empty() ? std::string() : again_warnings[0].text()));
  return 0;
}

}  // namespace gs::fuzz
