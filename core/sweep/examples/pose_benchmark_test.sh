#!/bin/sh
# SPDX-License-Identifier: MIT
# pose_benchmark.py on a small finished sweep: `table` counts its runs, and `diagnose` re-runs
# them with the same binary and finds the same outcomes, with every second of simulated time in
# a controller mode.  Usage: pose_benchmark_test.sh GLOBALSWARM SCRIPT_DIR WORK_DIR
set -eu
bin=$1 script=$2/pose_benchmark.py work=$3
rm -rf "$work" && mkdir -p "$work"
cat > "$work/small.toml" <<TOML
[sweep]
name = "pose_small"
scenario = "pose"
overrides = ["run.duration_s=40", "run.stop_when_decided=true"]
seed = 7
seeds = 1

[[parameter]]
keys = ["controller.pose.x_m", "controller.pose.y_m", "controller.pose.theta_rad"]
values = [[40.0, 22.0, 1.0471975511965976], [30.0, 15.0, 0.5]]

[[parameter]]
key = "noise.brownian_force_N"
values = [0.0, 20.0]

[outputs]
summary = ["outcome.held", "outcome.time_to_goal_s", "outcome.final_dx_m", "outcome.final_dy_m", "outcome.final_angle_error_deg", "outcome.final_position_error_m", "outcome.final_wall_clearance_m", "outcome.split_fraction_last_60s", "outcome.failure_wall", "outcome.failure_split", "outcome.failure_timeout", "simulated_s", "wall_s"]
TOML
"$bin" sweep "$work/small.toml" --out "$work/sweep" --jobs 2 --quiet
python3 "$script" table "$work/sweep" > "$work/table.md"
rows=$(grep -c '^| sweep |' "$work/table.md" || true)
[ "$rows" -eq 0 ] && { echo "no rows in the table"; cat "$work/table.md"; exit 1; }
n=$(awk -F'|' 'NR > 2 { n += $5 } END { print n }' "$work/table.md")
[ "$n" -eq 4 ] || { echo "the table counts $n runs, not 4"; cat "$work/table.md"; exit 1; }
python3 "$script" diagnose "$bin" "$work/sweep" > "$work/diagnose.txt"
cat "$work/diagnose.txt"
[ "$(grep -c '^run [0-3]: held' "$work/diagnose.txt")" -eq 4 ] || { echo "not 4 runs diagnosed"; exit 1; }
# The same binary and seed give the same outcome as the sweep's.
grep -E '^run [0-3]: held ([01]) \(sweep: \1\)' "$work/diagnose.txt" | wc -l | grep -qx 4 \
  || { echo "a re-run's outcome differs from the sweep's"; exit 1; }
# Each run's mode shares add up to 100 % (to rounding), and the total names the regathers.
awk -F'; ' '/^run / { n = split($2, a, ", "); s = 0; for (i = 1; i <= n; i++) { split(a[i], b, " "); s += b[2] + 0 }
                      if (s < 97 || s > 103) { print "mode shares add up to " s " %: " $0; bad = 1 } }
            END { exit bad }' "$work/diagnose.txt"
grep -q '^total: 4 runs' "$work/diagnose.txt"
grep -q '^regathers entered from: ' "$work/diagnose.txt"
python3 "$script" diagnose "$bin" "$work/sweep" --runs 9 > /dev/null 2>&1 && { echo "a missing run was accepted"; exit 1; }
echo "pose_benchmark.py table and diagnose: ok"
