#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The Python package's speed against the CLI, on `door` (144 robots).

  1. A Python PD controller (eqs. 4 and 5, computed in Python from w.stats() every step) stepping
     a gs.World with w.step(u=...), against `globalswarm run door` for the same number of steps:
     the target is at least 0.8x the CLI's speed.
  2. gs.run("door") against `globalswarm run door`: the target is within 5 %.

Each figure is the best of --repeats runs of CPU time (user + system: the process's own for
Python, the child's for the CLI), which other work on a busy machine disturbs far less than wall
time; wall times are printed beside. The CLI is timed as a whole process (start-up, simulation
and its CSV files).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py --globalswarm build/globalswarm
"""

import argparse
import math
import resource
import subprocess
import tempfile
import time

import globalswarm as gs


def cpu_s():
    """CPU seconds used so far by this process and by its finished children."""
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def best(f, repeats):
    """(best CPU s, best wall s) over `repeats` calls of f."""
    cpu, wall = [], []
    for _ in range(repeats):
        c0, t0 = cpu_s(), time.perf_counter()
        f()
        wall.append(time.perf_counter() - t0)
        cpu.append(cpu_s() - c0)
    return min(cpu), min(wall)


def python_pd(sc, steps):
    C, L = sc.get("controller.torque.C"), sc.get("object.length_m")
    kp, kd = sc.get("controller.kp_N_per_m"), sc.get("controller.kd_N_s_per_m")
    w = gs.World(sc)
    px, py = w.pivot_m
    for _ in range(steps):
        st = w.stats()
        theta = w.object_pose[2]
        (mx, my), (vx, vy) = st.mean, st.vmean
        gx, gy = px + C * L * math.cos(theta), py + C * L * math.sin(theta)
        w.step(u=(kp * (gx - mx) - kd * vx, kp * (gy - my) - kd * vy))
    return w


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--globalswarm", default="build/globalswarm", help="the CLI binary")
    ap.add_argument("--duration", type=float, default=20.0, help="simulated seconds (default 20: 1200 steps)")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    sc = gs.Scenario.builtin("door").set("controller.hysteresis.enabled", False)
    steps = round(args.duration / sc.dt_s)
    with tempfile.TemporaryDirectory() as tmp:
        def cli(*sets):
            cmd = [args.globalswarm, "run", "door", "--duration", str(args.duration), "--quiet", "--out", tmp]
            for s in sets:
                cmd += ["--set", s]
            subprocess.run(cmd, check=True)

        cli_pd = best(lambda: cli("controller.hysteresis.enabled=false"), args.repeats)
        py_pd = best(lambda: python_pd(sc, steps), args.repeats)
        cli_door = best(cli, args.repeats)
        py_run = best(lambda: gs.run("door", duration_s=args.duration), args.repeats)
    print(f"door, {sc.robot_count} robots, {steps} steps, best of {args.repeats}, CPU s (wall s):")
    print(f"  Python PD controller, w.step(u=...): {py_pd[0]:.3f} ({py_pd[1]:.3f}); CLI run, hysteresis off: "
          f"{cli_pd[0]:.3f} ({cli_pd[1]:.3f}); speed ratio {cli_pd[0] / py_pd[0]:.3f} (target >= 0.8)")
    print(f"  gs.run: {py_run[0]:.3f} ({py_run[1]:.3f}); CLI run: {cli_door[0]:.3f} ({cli_door[1]:.3f}); "
          f"gs.run / CLI {py_run[0] / cli_door[0]:.3f} (target <= 1.05)")


if __name__ == "__main__":
    main()
