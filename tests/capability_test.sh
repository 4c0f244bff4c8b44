#!/bin/sh
# SPDX-License-Identifier: MIT
# Proves the missing-capability rules (tests/capability.h, tests/capability.sh) on the real tests:
# each kind of capability test, run with its capability missing, is skipped (exit 77) and says
# why without GS_REQUIRE_ALL, and fails (exit 1) naming the capability with GS_REQUIRE_ALL=1.
#   usage: capability_test.sh SOURCE_DIR GL_GOLDEN_TEST GL_DISCOVERED_TEST FIRMWARE_SIM_TEST|none
# In CI (CI set), it also checks that GS_REQUIRE_ALL=1 reached the tests: .ci/run must export it.
set -u
src=$1 gl_main=$2 gl_listed=$3 firmware_sim=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT INT TERM
failures=0

# expect NAME CODE TEXT COMMAND...: COMMAND (run with GS_TEST_WITHOUT and GS_REQUIRE_ALL as the
# caller set them) exits CODE and prints TEXT.
expect() {
  name=$1 code=$2 text=$3
  shift 3
  "$@" >"$work/out" 2>&1
  rc=$?
  if [ "$rc" -ne "$code" ]; then
    echo "FAIL: $name: exit $rc, expected $code"; sed 's/^/    /' "$work/out" | tail -n 8; failures=$((failures + 1))
  elif ! grep -qF "$text" "$work/out"; then
    echo "FAIL: $name: no '$text' in:"; sed 's/^/    /' "$work/out" | tail -n 8; failures=$((failures + 1))
  else
    echo "ok: $name: exit $rc: $(grep -F "$text" "$work/out" | head -n 1)"
  fi
}

skipped="SKIPPED: capability"
failed() { echo "FAILED: required capability '$1' is missing (GS_REQUIRE_ALL=1)"; }

# 1. The GL tests' main() (tests/gl_test_main.cpp), capability named missing ...
expect "gl main, GS_TEST_WITHOUT=gl" 77 "$skipped 'gl' is missing: GS_TEST_WITHOUT=gl" \
  env -u GS_REQUIRE_ALL GS_TEST_WITHOUT=gl "$gl_main"
expect "gl main, GS_TEST_WITHOUT=gl, GS_REQUIRE_ALL=1" 1 "$(failed gl)" \
  env GS_REQUIRE_ALL=1 GS_TEST_WITHOUT=gl "$gl_main"
# ... and really missing: this Mesa then cannot make the core 3.3 context the renderer asks for.
expect "gl main, Mesa limited to GL 2.1" 77 "$skipped 'gl' is missing: auto backend: no OpenGL context" \
  env -u GS_REQUIRE_ALL -u GS_TEST_WITHOUT MESA_GL_VERSION_OVERRIDE=2.1 "$gl_main"
expect "gl main, Mesa limited to GL 2.1, GS_REQUIRE_ALL=1" 1 "$(failed gl)" \
  env -u GS_TEST_WITHOUT GS_REQUIRE_ALL=1 MESA_GL_VERSION_OVERRIDE=2.1 "$gl_main"
# Listing the tests (ctest's discovery at build time) needs no context.
expect "gl test listing without GL, GS_REQUIRE_ALL=1" 0 "RendererTest." \
  env GS_REQUIRE_ALL=1 GS_TEST_WITHOUT=gl "$gl_listed" --gtest_list_tests

# 2. The browser test of the report (shell, tests/capability.sh).
browser="$src/reports/report_browser_test.sh"
expect "browser, GS_TEST_WITHOUT=browser" 77 "$skipped 'browser' is missing" \
  env -u GS_REQUIRE_ALL GS_TEST_WITHOUT=browser sh "$browser" "$work"
expect "browser, GS_TEST_WITHOUT=browser, GS_REQUIRE_ALL=1" 1 "$(failed browser)" \
  env GS_REQUIRE_ALL=1 GS_TEST_WITHOUT=browser sh "$browser" "$work"
expect "browser, no chromium" 77 "$skipped 'browser' is missing: $work/no-chromium not found" \
  env -u GS_REQUIRE_ALL -u GS_TEST_WITHOUT CHROMIUM="$work/no-chromium" sh "$browser" "$work"
expect "browser, no chromium, GS_REQUIRE_ALL=1" 1 "$(failed browser): $work/no-chromium not found" \
  env -u GS_TEST_WITHOUT GS_REQUIRE_ALL=1 CHROMIUM="$work/no-chromium" sh "$browser" "$work"

# 3. The MPI test (shell).
mpi="$src/core/sweep/sweep_mpi_test.sh"
expect "mpi, GS_TEST_WITHOUT=mpi" 77 "$skipped 'mpi' is missing" \
  env -u GS_REQUIRE_ALL GS_TEST_WITHOUT=mpi sh "$mpi" /nonexistent/globalswarm /nonexistent.toml "$work/mpi"
expect "mpi, GS_TEST_WITHOUT=mpi, GS_REQUIRE_ALL=1" 1 "$(failed mpi)" \
  env GS_REQUIRE_ALL=1 GS_TEST_WITHOUT=mpi sh "$mpi" /nonexistent/globalswarm /nonexistent.toml "$work/mpi"

# 4. The firmware-in-the-loop test (C++), when simavr was there to build it.
if [ "$firmware_sim" != none ]; then
  expect "simavr, GS_TEST_WITHOUT=simavr" 77 "$skipped 'simavr' is missing" \
    env -u GS_REQUIRE_ALL GS_TEST_WITHOUT=simavr "$firmware_sim"
  expect "simavr, GS_TEST_WITHOUT=simavr, GS_REQUIRE_ALL=1" 1 "$(failed simavr)" \
    env GS_REQUIRE_ALL=1 GS_TEST_WITHOUT=simavr "$firmware_sim"
fi

# 5. The stand-in for a test whose capability was missing at configure time (CMake
#    gs_add_missing_capability_test), and the camera, never required.
expect "configure-time stand-in" 77 "$skipped 'simavr' is missing: libsimavr-dev not installed" \
  env -u GS_REQUIRE_ALL sh -c '. "$0" && gs_capability_missing simavr "libsimavr-dev not installed"' \
  "$src/tests/capability.sh"
expect "configure-time stand-in, GS_REQUIRE_ALL=1" 1 "$(failed simavr): libsimavr-dev not installed" \
  env GS_REQUIRE_ALL=1 sh -c '. "$0" && gs_capability_missing simavr "libsimavr-dev not installed"' \
  "$src/tests/capability.sh"
expect "camera, GS_REQUIRE_ALL=1" 77 "$skipped 'camera' is missing: no /dev/video0 (never required)" \
  env GS_REQUIRE_ALL=1 sh -c '. "$0" && gs_require camera "no /dev/video0" false' "$src/tests/capability.sh"
expect "GS_REQUIRE_ALL=0 skips" 77 "$skipped 'mpi' is missing" \
  env GS_REQUIRE_ALL=0 GS_TEST_WITHOUT=mpi sh "$mpi" /nonexistent/globalswarm /nonexistent.toml "$work/mpi"

# 6. In CI the variable must reach the tests (CI=true, as GitHub and GitLab set it).
case "${CI:-}" in
  "" | 0 | false) ;;
  *)
    if [ "${GS_REQUIRE_ALL:-}" = 1 ]; then
      echo "ok: CI=$CI and GS_REQUIRE_ALL=1 reached the tests"
    else
      echo "FAIL: CI=$CI but GS_REQUIRE_ALL='${GS_REQUIRE_ALL:-}': a skipped capability would pass unseen (.ci/run exports GS_REQUIRE_ALL=1)"
      failures=$((failures + 1))
    fi
    ;;
esac

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
echo "every capability test skips without GS_REQUIRE_ALL and fails with GS_REQUIRE_ALL=1"
