#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A door turned by a controller written in Python.

The swarm (144 robots, one global force for all of them) pushes a 12 m door hinged at its bottom
end. The controller below is the paper's pure torque control written out by hand: steer the
swarm's mean to a point 3/4 along the door (eq. 5) with a PD law (eq. 4); when the swarm has
spread out or flowed past the door, regather it in the top-left corner first (variance control).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/door_custom_controller.py --duration 30
"""

import argparse
import math

import globalswarm as gs


def my_controller(w, st, regathering):
    """Returns (u_N, regathering): the force on every robot, N, and the regather flag."""
    px, py = w.pivot_m
    theta = w.object_pose[2]
    goal = (px + 9.0 * math.cos(theta), py + 9.0 * math.sin(theta))  # 3/4 of the 12 m door
    spread = max(st.var)  # m^2
    past = max(abs(st.mean[0] - goal[0]), abs(st.mean[1] - goal[1])) < 0.5
    regathering = spread > 2.0 if regathering else (spread > 9.0 or past)
    if regathering:
        goal = (0.0, 21.0)  # the top-left corner: the walls squeeze the swarm together
    u = gs.controllers.pd_force(goal, st.mean, st.vmean, kp_N_per_m=12.0, kd_N_s_per_m=0.5)
    return u, regathering


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=30.0, help="simulated seconds (default 30)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    w = gs.World("door", seed=args.seed)
    start_deg = math.degrees(w.object_pose[2])
    regathering = False
    while w.t_s < args.duration:
        u, regathering = my_controller(w, w.stats(), regathering)
        w.step(u=u)
    end_deg = math.degrees(w.object_pose[2])
    print(f"door angle {start_deg:.1f} deg -> {end_deg:.1f} deg in {w.t_s:.1f} s "
          f"({w.step_index} steps, {w.robot_count} robots)")


if __name__ == "__main__":
    main()
