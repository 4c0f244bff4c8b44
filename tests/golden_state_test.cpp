// SPDX-License-Identifier: MIT
// Tests of the state-hash file (golden_state.h): hashing, round trip, mismatch messages, update
// mode keeping other entries, malformed files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/scenario.h"
#include "core/world.h"
#include "tests/golden_state.h"

namespace gs::tests {
namespace {

std::string path_of(const std::string& name) {
  const std::string d = std::string(GS_GOLDEN_WORK) + "/state_test";
  make_dirs(d);
  const std::string p = d + "/" + name;
  std::filesystem::remove(p);
  return p;
}

TEST(Fnv1a64, KnownValuesAndBitPatterns) {
  Fnv1a64 empty;
  EXPECT_EQ(empty.value(), 14695981039346656037ull);
  Fnv1a64 zero;
  zero.add_u64(0);  // eight zero bytes
  EXPECT_EQ(zero.value(), 0xa8c7f832281a39c5ull);
  Fnv1a64 a, b;
  a.add(0.0);
  b.add(-0.0);
  EXPECT_NE(a.value(), b.value());
}

TEST(GoldenState, RoundTripMismatchAndUpdate) {
  const Scenario s = load_scenario("translation");
  World w(s);
  const StateRecord r0 = state_record("translation", w);
  for (int k = 0; k < 30; ++k) w.step();
  const StateRecord r30 = state_record("translation", w);
  EXPECT_EQ(r30.step, 30);
  EXPECT_NE(r0.fnv1a64, r30.fnv1a64);

  const std::string p = path_of("states.toml");
  const auto missing = check_states(p, {r0}, false);
  EXPECT_FALSE(missing.passed);
  EXPECT_NE(missing.message.find("no entry [states.\"translation@0\"]"), std::string::npos) << missing.message;

  const auto up = check_states(p, {r0, r30}, true);
  EXPECT_TRUE(up.passed);
  EXPECT_TRUE(up.updated);
  EXPECT_TRUE(check_states(p, {r0, r30}, false).passed);
  const auto back = read_state_file(p);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.at("translation@30").fnv1a64, r30.fnv1a64);
  EXPECT_EQ(back.at("translation@30").object_x_m, r30.object_x_m);  // shortest round trip: exact

  // A changed state: the message says how far things moved.
  StateRecord moved = r30;
  moved.fnv1a64 ^= 1;
  moved.object_x_m += 0.25;
  const auto bad = check_states(p, {moved}, false);
  EXPECT_FALSE(bad.passed);
  EXPECT_NE(bad.message.find("object moved 0.25 m"), std::string::npos) << bad.message;

  // Updating one entry keeps the other.
  const auto up2 = check_states(p, {moved}, true);
  EXPECT_TRUE(up2.updated);
  const auto after = read_state_file(p);
  EXPECT_EQ(after.at("translation@0").fnv1a64, r0.fnv1a64);
  EXPECT_EQ(after.at("translation@30").fnv1a64, moved.fnv1a64);
  EXPECT_TRUE(check_states(p, {r0, r30}, true).updated);  // changed back: updated again
}

TEST(GoldenState, MalformedFileNamesFileLineAndField) {
  const std::string p = path_of("bad.toml");
  write_file_atomic(p, "[states.\"door@0\"]\nscenario = \"door\"\nstep = 0\nfnv1a64 = \"xyz\"\n");
  try {
    read_state_file(p);
    FAIL() << "no error";
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find(p + ":1: field 'fnv1a64'"), std::string::npos) << e.what();
  }
  write_file_atomic(p, "[states\n");
  EXPECT_THROW(read_state_file(p), gs::Error);
}

TEST(GoldenState, CiNeverUpdates) {
  const char* ci = std::getenv("CI");
  const char* up = std::getenv("GLOBALSWARM_UPDATE_GOLDEN");
  const std::string saved_ci = ci ? ci : "", saved_up = up ? up : "";
  ::setenv("GLOBALSWARM_UPDATE_GOLDEN", "1", 1);
  ::setenv("CI", "false", 1);
  EXPECT_TRUE(update_golden_requested());
  ::setenv("CI", "true", 1);
  EXPECT_THROW(update_golden_requested(), Error);
  ::unsetenv("GLOBALSWARM_UPDATE_GOLDEN");
  EXPECT_FALSE(update_golden_requested());
  if (ci) ::setenv("CI", saved_ci.c_str(), 1);
  else ::unsetenv("CI");
  if (up) ::setenv("GLOBALSWARM_UPDATE_GOLDEN", saved_up.c_str(), 1);
}

}  // namespace
}  // namespace gs::tests
