// SPDX-License-Identifier: MIT
#include "tests/capability.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace gs::tests {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

// stderr, as gtest's death tests read it; ctest's log keeps both streams.
void say(const std::string& line) {
  std::fflush(stdout);
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

std::string failure_line(std::string_view capability, std::string_view why) {
  return "FAILED: required capability '" + std::string(capability) +
         "' is missing (GS_REQUIRE_ALL=1): " + std::string(why);
}

}  // namespace

bool require_all() {
  const std::string v = env("GS_REQUIRE_ALL");
  return !(v.empty() || v == "0" || v == "false");
}

bool disabled_by_environment(std::string_view capability) {
  const std::string list = env("GS_TEST_WITHOUT");
  for (std::size_t begin = 0; begin <= list.size();) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    if (std::string_view(list).substr(begin, end - begin) == capability) return true;
    begin = end + 1;
  }
  return false;
}

bool never_required(std::string_view capability) { return capability == "camera"; }

void missing_capability(std::string_view capability, std::string_view why) {
  if (require_all() && !never_required(capability)) {
    say(failure_line(capability, why));
    std::exit(1);
  }
  say("SKIPPED: capability '" + std::string(capability) + "' is missing: " + std::string(why) +
      (never_required(capability) ? " (never required)" : " (GS_REQUIRE_ALL=1 makes this a failure)"));
  std::exit(kSkipExitCode);
}

void require_capability(std::string_view capability, const std::function<std::string()>& probe) {
  if (disabled_by_environment(capability)) {
    missing_capability(capability, "GS_TEST_WITHOUT=" + env("GS_TEST_WITHOUT") + " names it");
  }
  const std::string why = probe();
  if (!why.empty()) missing_capability(capability, why);
}

bool missing_capability_tolerated(std::string_view capability, std::string_view why) {
  if (require_all() && !never_required(capability)) {
    say(failure_line(capability, why));
    return false;
  }
  say("note: capability '" + std::string(capability) + "' is missing: " + std::string(why) +
      "; the checks that need it are left out (GS_REQUIRE_ALL=1 makes this a failure)");
  return true;
}

}  // namespace gs::tests
