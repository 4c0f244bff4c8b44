#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Are the fit's sds honest? Records N lock-step closed loops of the virtual rig with different
seeds (`virtual-rig SCENARIO --lockstep --seed K` and `validate` against it), fits each
(`globalswarm fit`) and prints, per parameter, how many of the N have the truth within 2 sd.

    python3 fit/bench/sd_coverage.py --globalswarm build/globalswarm [--scenario kilobot]
        [--duration 120] [--seeds 10] [--light-delay 0.0166667] [--speed 0.01] [--tau 0.5]
        [--keep DIR] [--change-segments] [--tracking-noise M] [-- VALIDATE_ARGS...]

The truth is the scenario's kilobot.speed_mps and kilobot.response_time_s (--speed, --tau: the
built-in scenarios' 0.01 m/s and 0.5 s). Arguments after `--` go to validate (e.g. --program ...).
--change-segments fits with `fit --change-segments` (stage 1 on light-change segments, for a slow
light program) instead of the default free stretches. --tracking-noise adds Gaussian noise of that sd
(m, per axis, seeded by the seed) to the recorded positions before the fit: the virtual rig writes
them to 10 um, a camera on a real rig is off by millimetres.
A bench, not a test: 10 seeds of 120 s take about two minutes on two cores.
"""
import argparse
import os
import random
import subprocess
import sys
import tempfile
import tomllib


def record(gs, scenario, duration, seed, out, extra):
    rig = subprocess.Popen([gs, "virtual-rig", scenario, "--lockstep", "--duration", str(duration), "--seed",
                            str(seed), "--wait", "60"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = [rig.stdout.readline().strip() for _ in range(2)]
    port = lines[0].removeprefix("serial ")
    tracker = lines[1].removeprefix("tracker ")
    v = subprocess.run([gs, "validate", scenario, "--port", port, "--tracker", tracker, "--out", out, "--duration",
                        str(duration), "--frame-flush", "0.003"] + extra, capture_output=True, text=True)
    rig.communicate(timeout=120)
    if v.returncode != 0:
        sys.exit(f"validate (seed {seed}) exited {v.returncode}:\n{v.stdout}{v.stderr}")


def add_tracking_noise(rec, sd, seed):
    """Rewrites rec/robots.csv with Gaussian noise of sd (m) added to x_m and y_m."""
    path = os.path.join(rec, "robots.csv")
    rng = random.Random(seed)
    out, cols = [], None
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                out.append(line)
                continue
            f = line.rstrip("\n").split(",")
            if cols is None:
                cols = {name: i for i, name in enumerate(f)}
                out.append(line)
                continue
            for c in ("x_m", "y_m"):
                f[cols[c]] = f"{float(f[cols[c]]) + rng.gauss(0.0, sd):.6f}"
            out.append(",".join(f) + "\n")
    with open(path + ".tmp", "w") as fh:
        fh.writelines(out)
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--globalswarm", default="build/globalswarm")
    ap.add_argument("--scenario", default="kilobot")
    ap.add_argument("--duration", type=float, default=120)
    ap.add_argument("--seeds", type=int, default=10, help="seeds 1..N")
    ap.add_argument("--light-delay", default="0.0166667", help="fit --light-delay (the virtual rig: 1/60 s)")
    ap.add_argument("--speed", type=float, default=0.01, help="true speed_mps")
    ap.add_argument("--tau", type=float, default=0.5, help="true response_time_s")
    ap.add_argument("--keep", help="keep the recordings in this folder")
    ap.add_argument("--change-segments", action="store_true", help="fit --change-segments")
    ap.add_argument("--tracking-noise", type=float, default=0.0, help="sd added to the recorded positions, m")
    ap.add_argument("validate_args", nargs="*", help="after --: passed to validate")
    a = ap.parse_args()
    truth = {"speed_mps": a.speed, "response_time_s": a.tau}
    within = {k: 0 for k in truth}
    work = a.keep or tempfile.mkdtemp(prefix="gs-sd-coverage-")
    os.makedirs(work, exist_ok=True)
    how = " --change-segments" if a.change_segments else ""
    noise = f", tracking noise {1e3 * a.tracking_noise:g} mm added" if a.tracking_noise > 0 else ""
    print(f"{a.scenario}, {a.duration:g} s, lock-step virtual rig{noise}, fit --light-delay {a.light_delay}{how}")
    print(f"{'seed':>4} {'speed_mps':>11} {'sd':>8} {'err/sd':>6} {'response_time_s':>15} {'sd':>8} {'err/sd':>6}")
    for seed in range(1, a.seeds + 1):
        rec = os.path.join(work, f"seed{seed}")
        record(a.globalswarm, a.scenario, a.duration, seed, rec, a.validate_args)
        if a.tracking_noise > 0:
            add_tracking_noise(rec, a.tracking_noise, seed)
        cal = os.path.join(work, f"seed{seed}.toml")
        f = subprocess.run([a.globalswarm, "fit", rec, "--out", cal, "--no-object", "--quiet", "--light-delay",
                            a.light_delay] + (["--change-segments"] if a.change_segments else []),
                           capture_output=True, text=True)
        if f.returncode not in (0, 3):
            sys.exit(f"fit (seed {seed}) exited {f.returncode}:\n{f.stdout}{f.stderr}")
        with open(cal, "rb") as fh:
            robot = tomllib.load(fh)["robot"]
        row = [f"{seed:>4}"]
        for k, t in truth.items():
            v, sd = robot.get(k), robot.get(k + "_sd")
            if v is None or sd is None:
                row.append(f"{'-':>11} {'-':>8} {'-':>6}")
                continue
            z = (v - t) / sd
            within[k] += abs(z) <= 2
            row.append(f"{v:>{11 if k == 'speed_mps' else 15}.6g} {sd:>8.2g} {z:>+6.2f}")
        print(" ".join(row), flush=True)
    for k in truth:
        print(f"{k}: truth within 2 sd in {within[k]} of {a.seeds}")
    if not a.keep:
        subprocess.run(["rm", "-rf", work])


if __name__ == "__main__":
    main()
