# SPDX-License-Identifier: MIT
"""Whole runs: gs.run(), the library form of `globalswarm run`."""

import json
import os

import numpy as np
import pandas as pd

from . import _core
from ._scenario import Scenario

__all__ = ["Run", "run", "TRAJECTORY_COLUMNS", "ROBOTS_COLUMNS"]

#: The trajectory.csv columns, in order (units in the names).
TRAJECTORY_COLUMNS = tuple(_core.TRAJECTORY_COLUMNS.split(","))
#: The robots.csv columns, in order.
ROBOTS_COLUMNS = ("step", "t_s", "id", "x_m", "y_m", "rho")


def _as_scenario(scenario):
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        s = os.fspath(scenario)
        return Scenario.load(s) if ("/" in s or s.endswith(".toml")) else Scenario.builtin(s)
    raise TypeError(f"expected a globalswarm.Scenario, a built-in name or a .toml path, got {type(scenario).__name__}")


class Run:
    """The result of run(): what a run folder holds, in memory.

    trajectory: pandas.DataFrame with the trajectory.csv columns (one row per run.log_every
        steps): step (int64), t_s (s), mode (str), object_x_m, object_y_m, object_theta_rad,
        mean_x_m, mean_y_m, var_x_m2, var_y_m2, cov_xy_m2, goal_x_m, goal_y_m, u_x_N, u_y_N,
        n_contact (int64), torque_input_Nm, torque_contact_Nm, target_theta_rad (NaN: none),
        line_a, line_b, line_c (NaN: no line), vmean_x_mps, vmean_y_mps, light_mask (Int64,
        <NA> in force mode). Floats are float64, bit-identical to the CSV's values.
    robots: pandas.DataFrame with the robots.csv columns (every run.robots_every steps): step,
        t_s (s), id, x_m, y_m (m), rho (0/1, eq. 2).
    summary: dict, what summary.json holds.
    scenario: the resolved Scenario the run used (its scenario.toml).
    out: the run folder, when run(..., out=DIR) wrote one, else None.
    """

    __slots__ = ("trajectory", "robots", "summary", "scenario", "out")

    def __init__(self, trajectory, robots, summary, scenario, out):
        self.trajectory = trajectory
        self.robots = robots
        self.summary = summary
        self.scenario = scenario
        self.out = out

    def __repr__(self):
        return (f"Run({self.summary.get('scenario')!r}, seed={self.summary.get('seed')}, "
                f"steps={self.summary.get('steps')}, rows={len(self.trajectory)}, out={self.out!r})")


def _trajectory_frame(cols):
    frame = pd.DataFrame({name: cols[name] for name in TRAJECTORY_COLUMNS if name != "light_mask"})
    mask = np.asarray(cols["light_mask"], dtype=np.int64)
    frame["light_mask"] = pd.arrays.IntegerArray(np.where(mask >= 0, mask, 0), mask < 0)
    return frame


def run(scenario, seed=None, duration_s=None, out=None, quiet=True):
    """Runs a scenario to the end, as `globalswarm run SCENARIO [--seed S] [--duration D]
    [--out DIR]` does, and returns a Run (trajectory and robots DataFrames, summary dict).

    scenario: a Scenario, a built-in name or a .toml path. seed: overrides run.seed.
    duration_s: overrides run.duration_s, s. out: also write the run folder (trajectory.csv,
    robots.csv, scenario.toml, summary.json, each atomically); None (default) writes no files.
    quiet: no progress line (a progress line is only ever shown on a terminal).

    The trajectory is bit-identical to the CLI's for the same scenario, overrides and seed. The
    GIL is released while the simulation runs, so threads run seeds in parallel. Raises
    SimulationError when the simulation stops itself, ScenarioError for bad overrides.
    """
    sc = _as_scenario(scenario)
    if seed is not None and (isinstance(seed, bool) or int(seed) != seed or seed < 0):
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    out_dir = None if out is None else os.fspath(out)
    res = _core.run(sc._handle, None if seed is None else int(seed),
                    None if duration_s is None else float(duration_s), out_dir, bool(quiet))
    robots = pd.DataFrame({name: res["robots"][name] for name in ROBOTS_COLUMNS})
    resolved = Scenario(_core.ScenarioHandle.from_toml(res["scenario_toml"], f"{sc.source} (resolved)"))
    return Run(_trajectory_frame(res["trajectory"]), robots, json.loads(res["summary"]), resolved, out_dir)
