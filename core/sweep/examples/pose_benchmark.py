#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The pose benchmark: its sweep files, and the table of a finished sweep.

  pose_benchmark.py files [--goals N] [--seed S]   write pose_benchmark*.toml beside this script
  pose_benchmark.py table DIR [DIR ...]            one row per controller (and start, noise) of runs.csv
  pose_benchmark.py diagnose BIN DIR [--runs I,J] [--set K=V ...] [--jobs N]
                                                   re-run runs of a finished sweep and say where their time went

The goals: N goal poses (48) drawn uniformly with Python's random.Random(S) (S = 2016): the
centre in [8, W - 8] x [8, H - 8] m (at least 8 m from every wall of the 74.67 x 42 m workspace
of the `pose` preset), the major-axis angle in [0, 180) deg. The second start pose is drawn the
same way, after the goals, until the 12 x 4 m object lies at least 1 m from every robot of the
preset's start grid. Each run lasts at most 600 s and stops once its goal is held for 30 s
(run.stop_when_decided; core/outcome.h states the rule and the failure causes).

  pose_benchmark.toml          the `pose` preset's controller, Alg. 2 steered by its push point (variant "steered",
                               the default): 48 goals x 2 starts x 2 noise levels (none, Brownian 20 N per robot)
                               = 192 runs
  pose_benchmark_printed.toml  Alg. 2 as printed: 48 goals from the preset's start, no noise
  pose_benchmark_naive.toml    Alg. 1 (the `pose-naive` preset, same object and robots): the same 48 runs

The table: per group, the success rate (goal held) with its Wilson 95 % interval, the time to goal
(median and 90th percentile, nearest-rank, over the successes), the final errors (median and
maximum of the per-axis position error, median of the angle error) and the failure causes.
The diagnosis re-runs the chosen runs (all by default) with the globalswarm binary BIN, from the
sweep's base_scenario.toml with each run's swept values and seed (so the same binary gives the same
runs), optionally with extra --set overrides, and prints per run and in total: the share of time in
each controller mode; the regathers, by the mode they interrupted; the time lost to regather loops
(a regather entered while repositioning right after a regather, to the start of the next one); and
the robots more than 5 m from the mean when a regather ends (the swarm's stragglers).
Standard library only.
"""
import argparse
import csv
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

W, H = 74.66666666666667, 42.0
MARGIN = 8.0
LENGTH, WIDTH = 12.0, 4.0
PRESET_START = (10.0, 22.0, math.pi / 2)
# The preset's grid: 144 robots of radius 0.2 m, 12 columns, pitch 0.4 m, from (0.4, 22).
GRID = [(0.4 + 0.4 * (i % 12), 22.0 + 0.4 * (i // 12)) for i in range(144)]
# Each controller's settings beyond its preset: the steered Alg. 2 (controllers/pose_steered.h),
# stated although it is the default, and Alg. 2 as printed.
EXTRA = {
    "pose_benchmark": ["controller.pose.variant=steered"],
    "pose_benchmark_printed": ["controller.pose.variant=printed"],
}
OUTPUTS = [
    "outcome.held", "outcome.time_to_goal_s", "outcome.final_dx_m", "outcome.final_dy_m",
    "outcome.final_angle_error_deg", "outcome.final_position_error_m", "outcome.final_wall_clearance_m",
    "outcome.split_fraction_last_60s", "outcome.failure_wall", "outcome.failure_split",
    "outcome.failure_timeout", "simulated_s", "wall_s",
]


def draw_pose(rng):
    return (MARGIN + (W - 2 * MARGIN) * rng.random(), MARGIN + (H - 2 * MARGIN) * rng.random(), math.pi * rng.random())


def gap_to_grid(pose):
    """The smallest distance (m) from a robot's disc of the grid to the object's rectangle."""
    x, y, t = pose
    e, n = (math.cos(t), math.sin(t)), (-math.sin(t), math.cos(t))
    best = math.inf
    for px, py in GRID:
        dx, dy = px - x, py - y
        u = max(abs(dx * e[0] + dy * e[1]) - LENGTH / 2, 0.0)
        v = max(abs(dx * n[0] + dy * n[1]) - WIDTH / 2, 0.0)
        best = min(best, math.hypot(u, v) - 0.2)
    return best


def draw(goals, seed):
    rng = random.Random(seed)
    g = [draw_pose(rng) for _ in range(goals)]
    while True:
        start = draw_pose(rng)
        if gap_to_grid(start) >= 1.0:
            return g, start


def tuples(poses):
    return ",\n".join(f"  [{x!r}, {y!r}, {t!r}]" for x, y, t in poses)


def sweep_text(name, what, scenario, table, goals, starts, noises, seed, n_goals):
    runs = len(goals) * len(starts) * len(noises)
    lines = [
        f"# {what}: {n_goals} goal poses x {len(starts)} start pose(s) x {len(noises)} noise level(s) = {runs} runs.",
        f"# Written by pose_benchmark.py files --goals {n_goals} --seed {seed} (its docstring gives the rule);",
        "# the table: pose_benchmark.py table DIR.",
        f"#   globalswarm sweep core/sweep/examples/{name}.toml --out {name} --jobs 2",
        "[sweep]",
        f'name = "{name}"',
        f'scenario = "{scenario}"',
        'overrides = ["run.duration_s=600", "run.stop_when_decided=true"'
        + "".join(f', "{o}"' for o in EXTRA.get(name, []))
        + "]",
        f"seed = {seed}",
        "seeds = 1",
        "",
        "[[parameter]]",
        f'keys = ["controller.{table}.x_m", "controller.{table}.y_m", "controller.{table}.theta_rad"]',
        "values = [",
        tuples(goals),
        "]",
        "",
        "[[parameter]]",
        'keys = ["object.x_m", "object.y_m", "object.theta_rad"]',
        "values = [",
        tuples(starts),
        "]",
        "",
        "[[parameter]]",
        'key = "noise.brownian_force_N"',
        f"values = [{', '.join(repr(float(v)) for v in noises)}]",
        "",
        "[outputs]",
        "summary = [" + ", ".join(f'"{o}"' for o in OUTPUTS) + "]",
        "",
    ]
    return "\n".join(lines)


def files(args):
    goals, start = draw(args.goals, args.seed)
    here = os.path.dirname(os.path.abspath(__file__))
    specs = [
        ("pose_benchmark", "Alg. 2 steered (controller.pose, the default variant)", "pose", "pose", [PRESET_START, start],
         [0.0, 20.0]),
        ("pose_benchmark_printed", "Alg. 2 as printed (controller.pose.variant = \"printed\")", "pose", "pose",
         [PRESET_START], [0.0]),
        ("pose_benchmark_naive", "Alg. 1 (controller.pose-naive)", "pose-naive", "pose-naive", [PRESET_START], [0.0]),
    ]
    for name, what, scenario, table, starts, noises in specs:
        with open(os.path.join(here, name + ".toml"), "w") as f:
            f.write(sweep_text(name, what, scenario, table, goals, starts, noises, args.seed, args.goals))


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def nearest_rank(xs, q):
    if not xs:
        return math.nan
    xs = sorted(xs)
    return xs[max(0, math.ceil(q * len(xs)) - 1)]


def median(xs):
    if not xs:
        return math.nan
    xs = sorted(xs)
    m = len(xs) // 2
    return xs[m] if len(xs) % 2 else 0.5 * (xs[m - 1] + xs[m])


def num(v):
    return float(v) if v not in ("", None) else math.nan


def table(args):
    print("| sweep | start | noise N | n | held | rate | Wilson 95 % | t goal median s | t goal p90 s "
          "| final axis err median / max m | angle err median deg | wall | split | timeout | error | sim s total |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for d in args.dirs:
        with open(os.path.join(d, "runs.csv")) as f:
            rows = list(csv.DictReader(f))
        groups = {}
        for r in rows:
            key = ("preset" if abs(num(r.get("object.x_m", "10")) - 10.0) < 1e-9 else "drawn",
                   num(r.get("noise.brownian_force_N", "0")))
            groups.setdefault(key, []).append(r)
        for (start, noise), rs in sorted(groups.items()):
            ok = [r for r in rs if r["status"] == "ok"]
            held = [r for r in ok if num(r["outcome.held"]) == 1]
            n, k = len(rs), len(held)
            lo, hi = wilson(k, n)
            t = [num(r["outcome.time_to_goal_s"]) for r in held]
            ax = [max(abs(num(r["outcome.final_dx_m"])), abs(num(r["outcome.final_dy_m"]))) for r in ok]
            ang = [num(r["outcome.final_angle_error_deg"]) for r in ok]
            cause = {c: sum(num(r[f"outcome.failure_{c}"]) == 1 for r in ok) for c in ("wall", "split", "timeout")}
            sim = sum(num(r["simulated_s"]) for r in ok)
            print(f"| {os.path.basename(os.path.normpath(d))} | {start} | {noise:g} | {n} | {k} | {k / n:.1%} "
                  f"| {lo:.1%} - {hi:.1%} | {median(t):.0f} | {nearest_rank(t, 0.9):.0f} "
                  f"| {median(ax):.2f} / {max(ax):.2f} | {median(ang):.1f} | {cause['wall']} | {cause['split']} "
                  f"| {cause['timeout']} | {n - len(ok)} | {sim:.0f} |")


def diagnose_one(bin_path, base, row, swept, extra, out):
    cmd = [bin_path, "run", base, "--quiet", "--out", out, "--set", "run.robots_every=30"]
    for k in swept:
        cmd += ["--set", f"{'run.seed' if k == 'seed' else k}={row[k]}"]
    for e in extra:
        cmd += ["--set", e]
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise SystemExit(f"pose_benchmark.py diagnose: run {row['run']} failed ({done.returncode}): {done.stderr}")
    with open(os.path.join(out, "trajectory.csv")) as f:
        tr = list(csv.DictReader(f))
    dt = num(tr[1]["t_s"]) - num(tr[0]["t_s"]) if len(tr) > 1 else 0.0
    modes, entered_from, segments = {}, {}, []
    for prev, r in zip([None] + tr[:-1], tr):
        modes[r["mode"]] = modes.get(r["mode"], 0.0) + dt
        if prev is None or prev["mode"] != r["mode"]:
            segments.append((r["mode"], num(r["t_s"])))
            if r["mode"] == "regather" and prev is not None:
                entered_from[prev["mode"]] = entered_from.get(prev["mode"], 0) + 1
    loops = sum(segments[i][1] - segments[i - 2][1] for i in range(2, len(segments))
                if segments[i][0] == "regather" and segments[i - 1][0] == "reposition" and segments[i - 2][0] == "regather")
    ends = [t for (m, _), (_, t) in zip(segments, segments[1:]) if m == "regather"]
    frames = {}
    with open(os.path.join(out, "robots.csv")) as f:
        for r in csv.DictReader(f):
            frames.setdefault(num(r["t_s"]), []).append((num(r["x_m"]), num(r["y_m"])))
    times = sorted(frames)
    stragglers = []
    for t_end in ends:
        p = frames[min(times, key=lambda t: abs(t - t_end))]
        mx, my = sum(x for x, _ in p) / len(p), sum(y for _, y in p) / len(p)
        stragglers.append(sum(math.hypot(x - mx, y - my) > 5.0 for x, y in p))
    with open(os.path.join(out, "summary.json")) as f:
        held = '"held": true' in f.read().replace("\n", "")
    return held, num(tr[-1]["t_s"]), modes, entered_from, loops, stragglers


def diagnose(args):
    with open(os.path.join(args.dir, "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    cols = list(rows[0].keys())
    swept = cols[cols.index("run") + 1:cols.index("status")]
    picked = rows
    if args.runs:
        wanted = [i.strip() for i in args.runs.split(",")]
        if all(i.isdigit() and int(i) < len(rows) for i in wanted):
            picked = [rows[int(i)] for i in wanted]
        else:
            raise SystemExit(f"pose_benchmark.py diagnose: --runs {args.runs}: not run indices of "
                             f"{os.path.join(args.dir, 'runs.csv')} (0 to {len(rows) - 1}, comma separated)")
    base = os.path.join(args.dir, "base_scenario.toml")
    tmp = tempfile.mkdtemp(prefix="pose_diagnose_")
    total = {"runs": 0, "held": 0, "was_held": 0, "sim_s": 0.0, "loops_s": 0.0}
    modes_all, from_all, strag_all = {}, {}, []
    try:
        def job(r):
            return r, diagnose_one(args.bin, base, r, swept, args.set, os.path.join(tmp, "r" + r["run"]))
        with ThreadPoolExecutor(args.jobs) as ex:
            for r, (held, sim, modes, entered, loops, strag) in ex.map(job, picked):
                total["runs"] += 1
                total["held"] += held
                total["was_held"] += num(r["outcome.held"]) == 1
                total["sim_s"] += sim
                total["loops_s"] += loops
                for k, v in modes.items():
                    modes_all[k] = modes_all.get(k, 0.0) + v
                for k, v in entered.items():
                    from_all[k] = from_all.get(k, 0) + v
                strag_all += strag
                share = ", ".join(f"{k} {v / sim:.0%}" for k, v in sorted(modes.items(), key=lambda kv: -kv[1]))
                print(f"run {r['run']}: held {int(held)} (sweep: {r['outcome.held']}), {sim:.0f} s; {share}; "
                      f"regathers {sum(entered.values())}, loops {loops:.0f} s, stragglers at regather ends "
                      f"{strag}", flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    sim = total["sim_s"] or 1.0
    print(f"total: {total['runs']} runs, held {total['held']} (sweep: {total['was_held']}), {total['sim_s']:.0f} s "
          f"simulated; " + ", ".join(f"{k} {v / sim:.1%}" for k, v in sorted(modes_all.items(), key=lambda kv: -kv[1])))
    print("regathers entered from: " + ", ".join(f"{k} {v}" for k, v in sorted(from_all.items(), key=lambda kv: -kv[1])))
    print(f"regather loops: {total['loops_s']:.0f} s ({total['loops_s'] / sim:.1%} of the time)")
    if strag_all:
        print(f"stragglers (> 5 m from the mean) at regather ends: median {median(strag_all):.0f}, "
              f"90th percentile {nearest_rank(strag_all, 0.9):.0f}, of {len(strag_all)} regathers")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    f = sub.add_parser("files")
    f.add_argument("--goals", type=int, default=48)
    f.add_argument("--seed", type=int, default=2016)
    t = sub.add_parser("table")
    t.add_argument("dirs", nargs="+")
    d = sub.add_parser("diagnose")
    d.add_argument("bin", help="the globalswarm binary")
    d.add_argument("dir", help="a finished sweep folder (runs.csv, base_scenario.toml)")
    d.add_argument("--runs", default="", help="run indices, comma separated (default: all)")
    d.add_argument("--set", action="append", default=[], help="an extra override KEY=VALUE (repeatable)")
    d.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    {"files": files, "table": table, "diagnose": diagnose}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
