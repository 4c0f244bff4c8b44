#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A seed study: the door task under Brownian noise for several seeds, run in parallel threads
(gs.run releases the GIL), the door angle over time of each plotted with matplotlib to a PNG.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/seed_study.py --seeds 8 --out door_seeds.png
"""

import argparse
import concurrent.futures
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import globalswarm as gs  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=8, help="seeds 1..N (default 8)")
    ap.add_argument("--duration", type=float, default=30.0, help="simulated seconds per run (default 30)")
    ap.add_argument("--noise", type=float, default=0.5, help="noise.brownian_force_N, N (default 0.5)")
    ap.add_argument("--out", default="door_seeds.png", help="PNG to write")
    args = ap.parse_args()

    sc = gs.Scenario.builtin("door").set("noise.brownian_force_N", args.noise)
    seeds = range(1, args.seeds + 1)
    with concurrent.futures.ThreadPoolExecutor() as pool:
        runs = list(pool.map(lambda s: gs.run(sc, seed=s, duration_s=args.duration), seeds))

    fig, ax = plt.subplots(figsize=(7, 4), dpi=100)
    for seed, r in zip(seeds, runs):
        t = r.trajectory
        ax.plot(t["t_s"], t["object_theta_rad"].map(math.degrees), lw=1, label=f"seed {seed}")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("door angle (deg)")
    ax.set_title(f"door, {sc.robot_count} robots, Brownian force up to {args.noise} N")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(args.out)
    finals = [r.summary["final_object"]["theta_deg"] for r in runs]
    print(f"{len(finals)} seeds: final door angle {min(finals):.1f} .. {max(finals):.1f} deg -> {args.out}")


if __name__ == "__main__":
    main()
