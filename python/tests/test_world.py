# SPDX-License-Identifier: MIT
"""gs.World stepped from Python: a Python controller equal to the built-in one, the documented
dtypes, shapes and units, and the errors."""

import math

import numpy as np
import pytest

import globalswarm as gs


def door_without_hysteresis():
    # Variance control off: the built-in door controller is then eqs. (5) and (4) alone.
    return gs.Scenario.builtin("door").set("controller.hysteresis.enabled", False)


def python_door_u(w, C, L, kp, kd):
    """Eqs. (5) and (4), written out: the goal C L along the door from its pivot, PD on the mean."""
    st = w.stats()
    px, py = w.pivot_m
    theta = w.object_pose[2]
    gx, gy = px + C * L * math.cos(theta), py + C * L * math.sin(theta)
    (mx, my), (vx, vy) = st.mean, st.vmean
    return (kp * (gx - mx) - kd * vx, kp * (gy - my) - kd * vy)


def test_python_controller_equals_the_built_in_door_controller():
    sc = door_without_hysteresis()
    C, L = sc.get("controller.torque.C"), sc.get("object.length_m")
    kp, kd = sc.get("controller.kp_N_per_m"), sc.get("controller.kd_N_s_per_m")
    builtin, python = gs.World(sc), gs.World(sc)
    for k in range(600):  # 10 s: the door turns under it
        builtin.step()
        python.step(u=python_door_u(python, C, L, kp, kd))
        assert np.array_equal(python.robots_xy, builtin.robots_xy), f"step {k + 1}"
        assert python.object_pose == builtin.object_pose, f"step {k + 1}"
    assert builtin.object_pose[2] < math.pi / 2 - 0.1  # it did turn (from 90 deg)


def test_the_controllers_module_gives_the_same_force():
    sc = door_without_hysteresis()
    CL = sc.get("controller.torque.C") * sc.get("object.length_m")
    kp, kd = sc.get("controller.kp_N_per_m"), sc.get("controller.kd_N_s_per_m")
    a, b = gs.World(sc), gs.World(sc)
    for _ in range(120):
        st = b.stats()
        goal = gs.controllers.torque_goal(b.pivot_m, b.object_pose[2], CL)
        assert goal == b.goal()
        u = gs.controllers.pd_force(goal, st.mean, st.vmean, kp, kd)
        assert u == (b.command()["u_x_N"], b.command()["u_y_N"])
        a.step()
        b.step(u=u)
    assert np.array_equal(a.robots_xy, b.robots_xy)


def test_world_steps_as_run_does():
    run = gs.run("door", duration_s=2.0)
    w = gs.World("door")
    rows = [w.row()]
    for _ in range(120):
        w.step()
        rows.append(w.row())
    for col in ("t_s", "object_theta_rad", "mean_x_m", "var_y_m2", "u_x_N", "torque_contact_Nm"):
        assert [r[col] for r in rows] == run.trajectory[col].tolist(), col
    assert [r["mode"] for r in rows] == run.trajectory["mode"].tolist()


def test_goal_is_pure():
    # Asking for the goal (and the stats, the command) on every step changes nothing.
    asked, left = gs.World("door"), gs.World("door")
    for _ in range(300):
        for _ in range(3):
            asked.goal(), asked.stats(), asked.command()
        asked.step()
        left.step()
    assert np.array_equal(asked.robots_xy, left.robots_xy)
    assert asked.goal() == left.goal() == (asked.command()["goal_x_m"], asked.command()["goal_y_m"])


def test_dtypes_shapes_and_units():
    w = gs.World("door", seed=2)
    assert w.step_index == 0 and w.t_s == 0.0
    xy = w.robots_xy
    assert xy.dtype == np.float64 and xy.shape == (144, 2)
    assert xy[0].tolist() == [2.0, 16.0]  # the grid's first robot (grid_x0_m, grid_y0_m)
    for _ in range(30):
        w.step()
    assert w.step_index == 30 and w.t_s == 30 * (1.0 / 60.0)
    assert w.dt_s == 1.0 / 60.0
    assert w.robots_v.shape == (144, 2) and w.robots_v.dtype == np.float64
    pose = w.object_pose
    assert len(pose) == 3 and all(isinstance(v, float) for v in pose)
    assert w.pivot_m == (gs.Scenario.builtin("door").get("object.pivot_x_m"), 0.2)
    st = w.stats()
    xy = w.robots_xy
    # Population statistics (divide by N), as documented.
    assert st.mean == pytest.approx(tuple(xy.mean(axis=0)), abs=1e-12)
    assert st.var == pytest.approx((xy[:, 0].var(), xy[:, 1].var()), abs=1e-9)
    cov = ((xy[:, 0] - xy[:, 0].mean()) * (xy[:, 1] - xy[:, 1].mean())).mean()
    assert st.cov == pytest.approx(cov, abs=1e-9)
    assert st.vmean == pytest.approx(tuple(w.robots_v.mean(axis=0)), abs=1e-12)
    assert (st.mean_x_m, st.var_y_m2, st.cov_xy_m2, st.vmean_x_mps) == (st.mean[0], st.var[1], st.cov, st.vmean[0])
    assert st.rho.dtype == np.int64 and st.rho.shape == (144,)
    assert set(np.unique(st.rho)) <= {0, 1} and st.n_contact == int(st.rho.sum())
    assert isinstance(st.torque_input_Nm, float) and isinstance(st.torque_contact_Nm, float)
    assert w.light_mask is None
    xy[0, 0] = -5.0  # a copy: the world is untouched
    assert w.robots_xy[0, 0] != -5.0


def test_a_steady_force_moves_a_free_robot_as_box2d_integrates_it():
    sc = gs.Scenario.builtin("door")
    w = gs.World(sc)
    x0 = w.robots_xy[0, 0]
    for _ in range(30):
        w.step(u=(2.0, 0.0))
    m = sc.get("robots.density_kg_m2") * math.pi * sc.get("robots.radius_m") ** 2
    dt, c = 1 / 60, sc.get("physics.robot_damping_per_s")
    # overdamped: the velocity is reset every step, so each step moves it dt^2 F / m, less Box2D's
    # linear damping v / (1 + dt c)
    assert w.robots_xy[0, 0] - x0 == pytest.approx(30 * dt**2 * 2.0 / m / (1 + dt * c), abs=1e-5)  # float32 positions
    st = gs.World(sc)
    st.step(u=np.array([0.0, 0.0]))  # a numpy array of shape (2,) is a force too
    assert np.array_equal(st.robots_xy, gs.World(sc).robots_xy)


def test_lights_mode():
    w = gs.World("kilobot")
    assert isinstance(w.light_mask, int) and 0 <= w.light_mask <= 255
    assert w.object_pose is None and w.pivot_m is None
    start = w.robots_xy
    for _ in range(120):
        w.step(lights=0x05)  # N and E lit
    d = (w.robots_xy - start).mean(axis=0)
    assert d[0] > 0 and d[1] > 0  # toward the north-east
    # The controller's own mask given back is step() bit for bit (heading noise on).
    a, b = gs.World("kilobot", seed=4), gs.World("kilobot", seed=4)
    for _ in range(60):
        mask = b.light_mask
        a.step()
        b.step(lights=mask)
    assert np.array_equal(a.robots_xy, b.robots_xy)


@pytest.mark.parametrize("kwargs, match", [
    ({"u": (float("nan"), 0.0)}, "not finite"),
    ({"u": (1.0, float("inf"))}, "not finite"),
    ({"u": (1.0, 2.0, 3.0)}, "two numbers"),
    ({"u": np.zeros((2, 2))}, "two numbers"),
    ({"u": "ab"}, "two numbers"),
    ({"u": 3.0}, "two numbers"),
    ({"lights": 5}, "force mode"),
    ({"u": (1.0, 0.0), "lights": 1}, "not both"),
])
def test_bad_input_in_force_mode_raises_value_error(kwargs, match):
    w = gs.World("door")
    with pytest.raises(ValueError, match=match):
        w.step(**kwargs)
    assert w.step_index == 0  # no step taken


@pytest.mark.parametrize("kwargs, match", [
    ({"u": (1.0, 0.0)}, "lights mode"),
    ({"lights": 256}, "outside 0..255"),
    ({"lights": -1}, "outside 0..255"),
    ({"lights": 1.5}, "int mask"),
    ({"lights": True}, "int mask"),
])
def test_bad_input_in_lights_mode_raises_value_error(kwargs, match):
    w = gs.World("kilobot")
    with pytest.raises(ValueError, match=match):
        w.step(**kwargs)
    assert w.step_index == 0


def test_a_simulation_that_stops_itself_raises_simulation_error():
    # An absurd force into the wall without continuous collision pushes robots through it.
    sc = gs.Scenario.builtin("door").set("physics.continuous", False)
    w = gs.World(sc)
    with pytest.raises(gs.SimulationError) as e:
        for _ in range(100):
            w.step(u=(-1e7, 0.0))
    assert isinstance(e.value, RuntimeError) and isinstance(e.value, gs.Error)
    assert e.value.step == w.step_index and e.value.step >= 1
    assert e.value.body.startswith("robot ")
    assert f"step {e.value.step} " in str(e.value) and "left the workspace" in str(e.value)
    # The same from the scenario's own controller, in gs.run.
    bad = gs.Scenario.builtin("door").update({
        "controller.type": "mean", "controller.mean.goal_x_m": -1000, "controller.kp_N_per_m": 1e6,
        "controller.hysteresis.enabled": False, "physics.continuous": False})
    with pytest.raises(gs.SimulationError) as e:
        gs.run(bad, duration_s=5)
    assert e.value.body.startswith("robot ")


def test_steps_and_seed():
    a, b = gs.World("door"), gs.World("door")
    a.steps(50)
    for _ in range(50):
        b.step()
    assert np.array_equal(a.robots_xy, b.robots_xy)
    with pytest.raises(ValueError):
        a.steps(-1)
    # The seed places a random layout.
    r1, r2 = gs.World("kilobot", seed=1), gs.World("kilobot", seed=2)
    assert not np.array_equal(r1.robots_xy, r2.robots_xy)
    assert np.array_equal(r1.robots_xy, gs.World("kilobot", seed=1).robots_xy)
