#!/bin/sh
# SPDX-License-Identifier: MIT
# `globalswarm figure` with broken definitions: exit code 2, a message naming file, line and
# key, and no output files. Usage: figure_cli_test.sh GLOBALSWARM WORKDIR
set -u
bin=$1
work=$2
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# expect_error NAME MESSAGE: writes $work/NAME.toml from stdin, runs it, checks the error.
expect_error() {
  cat > "$work/$1.toml"
  "$bin" figure "$work/$1.toml" --out "$work/out-$1" --quiet 2> "$work/$1.err"
  code=$?
  [ "$code" -eq 2 ] || fail "$1: exit code $code, expected 2"
  grep -qF -- "$2" "$work/$1.err" || fail "$1: stderr lacks '$2': $(cat "$work/$1.err")"
  [ ! -e "$work/out-$1/broken.png" ] || fail "$1: wrote a PNG"
}

expect_error column "$work/column.toml:9: field 'panel[1].series[1].y': unknown column 'no_such_column'" <<'TOML'
[figure]
name = "broken"
[[run]]
id = "a"
scenario = "door"
[[panel]]
  [[panel.series]]
  run = "a"
  y = "no_such_column"
TOML

expect_error syntax "$work/syntax.toml:2:" <<'TOML'
[figure]
name = "broken
TOML

expect_error scenario "$work/scenario.toml:3: field 'run[1]': run 'a': " <<'TOML'
[figure]
name = "broken"
[[run]]
id = "a"
scenario = "door"
overrides = ["controller.torque.C=banana"]
[[panel]]
  [[panel.series]]
  run = "a"
  y = "tilt_deg"
TOML

expect_error sheet_key "$work/sheet_key.toml:9: field 'sheet.times': unknown key" <<'TOML'
[figure]
name = "broken"
kind = "sheet"
[[run]]
id = "a"
scenario = "door"
[sheet]
fractions = [0, 1]
times = [3]
[[sheet.row]]
run = "a"
TOML

# A contact sheet needs GL: with a context it writes NAME.png only (its runs' scratch folder
# removed); without one it fails at once with exit code 2 and says so.
cat > "$work/sheet.toml" <<'TOML'
[figure]
name = "door_sheet"
kind = "sheet"
[[run]]
id = "a"
scenario = "door"
overrides = ["run.duration_s=1"]
[sheet]
tile_width_px = 160
tile_height_px = 90
times_s = [0, 1]
[[sheet.row]]
run = "a"
TOML
"$bin" figure "$work/sheet.toml" --out "$work/out-sheet" --quiet 2> "$work/sheet.err"
code=$?
if [ "$code" -eq 0 ]; then
  [ "$(ls -A "$work/out-sheet")" = "door_sheet.png" ] || fail "sheet: wrote $(ls -A "$work/out-sheet")"
else
  [ "$code" -eq 2 ] || fail "sheet: exit code $code"
  grep -qF "figure 'door_sheet' is a contact sheet and needs an OpenGL context" "$work/sheet.err" || fail "sheet: $(cat "$work/sheet.err")"
fi

"$bin" figure no-such-figure --out "$work/x" 2> "$work/name.err"
[ $? -eq 2 ] || fail "unknown name: exit code not 2"
grep -qF "unknown figure 'no-such-figure' (built-in figures: " "$work/name.err" || fail "unknown name: $(cat "$work/name.err")"

"$bin" figures > "$work/list.txt" || fail "figures failed"
grep -q '^fig5 ' "$work/list.txt" || fail "figures does not list fig5"
grep -q '^fig9 ' "$work/list.txt" || fail "figures does not list the sheet fig9"
echo "ok"
