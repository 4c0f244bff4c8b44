# SPDX-License-Identifier: MIT
# The shell side of tests/capability.h, with the same rules, for tests written in sh. Source it:
#   . "$(dirname "$0")/../tests/capability.sh"
#   gs_require browser "$chromium not found (Debian package chromium)" test -x "$chromium"
# Without GS_REQUIRE_ALL a missing capability skips the test (exit 77) and says why; with
# GS_REQUIRE_ALL=1 (.ci/run) it fails (exit 1) naming what is missing. GS_TEST_WITHOUT=a,b makes
# the named capabilities count as missing. "camera" is never required.

# gs_truthy VALUE: VALUE is set to anything but "", "0" or "false".
gs_truthy() {
  case "${1:-}" in "" | 0 | false) return 1 ;; *) return 0 ;; esac
}

# gs_capability_missing CAPABILITY WHY: the one exit of a test whose capability is missing.
gs_capability_missing() {
  if gs_truthy "${GS_REQUIRE_ALL:-}" && [ "$1" != camera ]; then
    echo "FAILED: required capability '$1' is missing (GS_REQUIRE_ALL=1): $2" >&2
    exit 1
  fi
  if [ "$1" = camera ]; then
    echo "SKIPPED: capability '$1' is missing: $2 (never required)" >&2
  else
    echo "SKIPPED: capability '$1' is missing: $2 (GS_REQUIRE_ALL=1 makes this a failure)" >&2
  fi
  exit 77
}

# gs_require CAPABILITY WHY COMMAND...: runs COMMAND quietly; when it fails, or GS_TEST_WITHOUT
# names CAPABILITY (then COMMAND is not run), the capability is missing, for the reason WHY.
gs_require() {
  gs_cap=$1 gs_why=$2
  shift 2
  case ",${GS_TEST_WITHOUT:-}," in
    *",$gs_cap,"*) gs_capability_missing "$gs_cap" "GS_TEST_WITHOUT=$GS_TEST_WITHOUT names it" ;;
  esac
  "$@" >/dev/null 2>&1 || gs_capability_missing "$gs_cap" "$gs_why"
}
