# SPDX-License-Identifier: MIT
"""gs.run against `globalswarm run`: the same trajectory bit for bit, the same files."""

import concurrent.futures
import json
import os

import numpy as np
import pandas as pd
import pytest

import globalswarm as gs


def read_trajectory(path):
    # round_trip: the CSV holds shortest round-trip doubles, read back to the same bits.
    return pd.read_csv(path, float_precision="round_trip", dtype={"light_mask": "Int64", "mode": str})


def assert_frames_bit_equal(got, want):
    assert list(got.columns) == list(want.columns)
    assert len(got) == len(want)
    for c in want.columns:
        a, b = got[c], want[c]
        if c == "mode":
            assert a.tolist() == b.tolist(), c
        elif c == "light_mask":
            assert a.isna().tolist() == b.isna().tolist(), c
            assert a.dropna().astype("int64").tolist() == b.dropna().astype("int64").tolist(), c
        elif a.dtype == np.float64 or b.dtype == np.float64:
            x, y = a.to_numpy(np.float64), b.to_numpy(np.float64)
            # The same bits (NaN in the same cells, -0.0 kept apart from 0.0).
            assert np.array_equal(x.view(np.int64), y.view(np.int64)), c
        else:
            assert np.array_equal(a.to_numpy(np.int64), b.to_numpy(np.int64)), c


def test_door_trajectory_bit_for_bit_with_the_cli(cli, scratch):
    out = scratch / "cli"
    cli("run", "door", "--seed", 3, "--duration", 4, "--set", "controller.torque.C=0.5", "--quiet", "--out", out)
    sc = gs.Scenario.builtin("door").set("controller.torque.C", 0.5)
    run = gs.run(sc, seed=3, duration_s=4.0)
    want = read_trajectory(out / "trajectory.csv")
    assert len(want) == 241  # steps 0..240 at dt = 1/60 s
    assert_frames_bit_equal(run.trajectory, want)
    robots = pd.read_csv(out / "robots.csv", float_precision="round_trip")
    assert_frames_bit_equal(run.robots, robots)
    assert run.scenario.to_toml() == (out / "scenario.toml").read_text()
    summary = json.loads((out / "summary.json").read_text())
    for timing in ("wall_s", "real_time_factor"):
        summary.pop(timing)
        run.summary.pop(timing)
    assert run.summary == summary


def test_lights_mode_and_brownian_noise_bit_for_bit(cli, scratch):
    out = scratch / "cli"
    cli("run", "kilobot", "--seed", 7, "--duration", 3, "--quiet", "--out", out)
    run = gs.run("kilobot", seed=7, duration_s=3)
    want = read_trajectory(out / "trajectory.csv")
    assert want["light_mask"].notna().all()
    assert_frames_bit_equal(run.trajectory, want)
    out2 = scratch / "cli-noise"
    cli("run", "door", "--duration", 2, "--set", "noise.brownian_force_N=0.3", "--quiet", "--out", out2)
    noisy = gs.run(gs.Scenario.builtin("door").set("noise.brownian_force_N", 0.3), duration_s=2)
    assert_frames_bit_equal(noisy.trajectory, read_trajectory(out2 / "trajectory.csv"))
    assert noisy.trajectory["light_mask"].isna().all()


def test_out_writes_the_clis_files(cli, scratch):
    cli("run", "orientation", "--duration", 2, "--seed", 5, "--quiet", "--out", scratch / "cli")
    run = gs.run("orientation", seed=5, duration_s=2, out=scratch / "py")
    assert run.out == str(scratch / "py")
    for name in ("trajectory.csv", "robots.csv", "scenario.toml"):
        assert (scratch / "py" / name).read_bytes() == (scratch / "cli" / name).read_bytes(), name
    assert json.loads((scratch / "py" / "summary.json").read_text())["steps"] == 120


def test_no_files_without_out(scratch):
    before = set(os.listdir(scratch))
    cwd = os.getcwd()
    os.chdir(scratch)
    try:
        gs.run("door", duration_s=0.5)
    finally:
        os.chdir(cwd)
    assert set(os.listdir(scratch)) == before


def test_dtypes_and_units_of_the_frames():
    run = gs.run("door", duration_s=1.0)
    t = run.trajectory
    assert tuple(t.columns) == gs.TRAJECTORY_COLUMNS
    assert t["step"].dtype == np.int64 and t["n_contact"].dtype == np.int64
    for c in ("t_s", "object_x_m", "mean_x_m", "var_x_m2", "u_x_N", "torque_input_Nm", "vmean_x_mps", "line_a"):
        assert t[c].dtype == np.float64, c
    assert str(t["light_mask"].dtype) == "Int64"
    assert t["t_s"].iloc[-1] == pytest.approx(1.0)
    assert t["line_a"].isna().all()  # the door follows no line
    assert set(t["mode"]) <= {"push", "regather"}
    r = run.robots
    assert tuple(r.columns) == gs.ROBOTS_COLUMNS
    assert r["id"].dtype == np.int64 and r["rho"].dtype == np.int64
    assert len(r) == 144 * 7  # every 10 steps: 0, 10, ..., 60
    assert run.summary["robots"] == 144 and run.summary["steps"] == 60


def test_threads_run_seeds_in_parallel_with_the_serial_results():
    sc = gs.Scenario.builtin("door").set("noise.brownian_force_N", 0.5)  # the seed draws the noise
    seeds = [1, 2, 3, 4]

    def final_x(seed):
        return gs.run(sc, seed=seed, duration_s=1.0).trajectory["mean_x_m"].iloc[-1]

    serial = [final_x(s) for s in seeds]
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(final_x, seeds))
    assert threaded == serial
    assert len(set(serial)) == 4


def test_bad_arguments():
    with pytest.raises(ValueError, match="duration_s"):
        gs.run("door", duration_s=float("nan"))
    with pytest.raises(ValueError, match="seed"):
        gs.run("door", seed=-1)
    with pytest.raises(gs.ScenarioError, match="unknown scenario"):
        gs.run("no-such-task")
