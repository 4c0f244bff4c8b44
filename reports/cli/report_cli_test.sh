#!/bin/sh
# SPDX-License-Identifier: MIT
# `globalswarm report --pose-benchmark` with folders that are not finished benchmark sweeps: exit
# code 2 and a message naming the folder or file, before any simulation and without writing the
# report's folder. Usage: report_cli_test.sh GLOBALSWARM WORKDIR
set -u
bin=$1
work=$2
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# expect_error NAME MESSAGE ARG: runs the report with --pose-benchmark ARG, checks the error.
expect_error() {
  "$bin" report --quick --quiet --out "$work/out-$1" --pose-benchmark "$3" 2> "$work/$1.err"
  code=$?
  [ "$code" -eq 2 ] || fail "$1: exit code $code, expected 2"
  grep -qF -- "$2" "$work/$1.err" || fail "$1: stderr lacks '$2': $(cat "$work/$1.err")"
  [ ! -e "$work/out-$1" ] || fail "$1: wrote $work/out-$1"
}

expect_error missing "--pose-benchmark: $work/nope is not a folder" "$work/nope"
mkdir -p "$work/empty/sub"
expect_error empty "--pose-benchmark: $work/empty holds no runs.csv, and no sub-folder of it does" "$work/empty"
mkdir -p "$work/nobase"
printf 'run,status\n0,ok\n' > "$work/nobase/runs.csv"
expect_error nobase "$work/nobase/base_scenario.toml: missing" "$work/nobase"
"$bin" scenarios --show pose > "$work/base.toml" 2> /dev/null || fail "scenarios --show pose failed"
mkdir -p "$work/nocolumn"
cp "$work/base.toml" "$work/nocolumn/base_scenario.toml"
printf 'run,controller.pose.x_m,controller.pose.y_m,controller.pose.theta_rad,status,error\n0,30,20,1,ok,\n' \
  > "$work/nocolumn/runs.csv"
expect_error nocolumn "$work/nocolumn/runs.csv:1: missing column 'outcome.held'" "$work/nocolumn"
echo "ok"
