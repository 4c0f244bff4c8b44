// SPDX-License-Identifier: MIT
// What a test does when something it needs is not on the machine: an OpenGL context, simavr and
// the AVR toolchain, a browser, mpirun. One place, so that every such test behaves the same way.
//
// Why it exists: a test that skips itself (exit 77, which ctest reports as "skipped") is right on
// a laptop without Chromium, and wrong in CI, where a skip would hide a broken backend as a pass.
//   * Without GS_REQUIRE_ALL, a missing capability skips the test (exit 77) and says why.
//   * With GS_REQUIRE_ALL=1 (.ci/run sets it), it fails the test (exit 1), naming what is missing.
//   * GS_TEST_WITHOUT=gl,browser makes the named capabilities count as missing whatever the machine
//     has; tests/capability_test.sh uses it to prove both paths.
// A camera device is never required: "camera" skips even with GS_REQUIRE_ALL=1.
//
// A new capability joins with one line in its test, e.g. in C++:
//   gs::tests::require_capability("opencv", [] { return opencv_works() ? "" : "OpenCV 4 not usable"; });
// and in a shell test (tests/capability.sh, the same rules):
//   gs_require python "python3 with numpy and pandas (python3-numpy python3-pandas)" python3 -c 'import numpy, pandas'
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace gs::tests {

/// The exit code ctest counts as skipped (the tests' SKIP_RETURN_CODE).
inline constexpr int kSkipExitCode = 77;

/// True when GS_REQUIRE_ALL is set to anything but "", "0" or "false".
bool require_all();

/// True when `capability` is one of the comma-separated names in GS_TEST_WITHOUT.
bool disabled_by_environment(std::string_view capability);

/// True for the capabilities no run may require, even with GS_REQUIRE_ALL=1 (a camera device).
bool never_required(std::string_view capability);

/// The one exit of a test whose capability is missing. Prints on stderr
///   SKIPPED: capability 'gl' is missing: WHY (...)                        and exits 77, or
///   FAILED: required capability 'gl' is missing (GS_REQUIRE_ALL=1): WHY   and exits 1.
[[noreturn]] void missing_capability(std::string_view capability, std::string_view why);

/// Runs `probe`, which returns "" when the capability works and otherwise why it does not, and calls
/// missing_capability() when it does not. A capability named in GS_TEST_WITHOUT is missing without
/// running the probe.
void require_capability(std::string_view capability, const std::function<std::string()>& probe);

/// For a test that accepts a degraded result when a capability is missing (the report without its
/// contact sheets): prints a note and returns true without GS_REQUIRE_ALL; with it (and unless the
/// capability is never required), prints the failure line and returns false, so the caller fails.
bool missing_capability_tolerated(std::string_view capability, std::string_view why);

}  // namespace gs::tests
