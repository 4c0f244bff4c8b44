# SPDX-License-Identifier: MIT
"""gs.Scenario: the same keys, checks, messages and warnings as the CLI's --set."""

import warnings

import pytest

import globalswarm as gs


def cli_error(cli, *args):
    p = cli(*args, check=False)
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("globalswarm: error: ")
    return line[len("globalswarm: error: "):]


def test_builtin_names_are_the_clis(cli):
    assert gs.scenarios() == cli("scenarios", "--names").stdout.split()
    assert "door" in gs.scenarios()


def test_to_toml_is_the_clis_resolved_file(cli):
    for name in ("door", "kilobot", "pose"):
        assert gs.Scenario.builtin(name).to_toml() == cli("scenarios", "--show", name).stdout, name


def test_set_and_get():
    sc = gs.Scenario.builtin("door")
    assert sc.get("controller.torque.C") == 0.625
    assert sc.set("controller.torque.C", 0.5) is sc
    assert sc.get("controller.torque.C") == 0.5
    sc.set("robots.count", 100).set("physics.continuous", False).set("controller.type", "mean")
    assert (sc.robot_count, sc.get("physics.continuous"), sc.controller_type) == (100, False, "mean")
    sc.set("robots.count=64")  # the --set form
    assert sc.robot_count == 64
    sc.set("noise.brownian_force_N", 0.1 + 0.2)  # floats are written in round-trip form
    assert sc.get("noise.brownian_force_N") == 0.1 + 0.2
    assert sc.overrides[-1] == "noise.brownian_force_N=0.30000000000000004"
    copy = sc.copy().set("robots.count", 10)
    assert sc.robot_count == 64 and copy.robot_count == 10


def test_old_flat_key_warns_with_the_new_key():
    sc = gs.Scenario.builtin("door")
    with pytest.warns(gs.ScenarioWarning, match=r"controller\.torque\.C") as rec:
        sc.set("controller.C", 0.5)
    assert sc.get("controller.torque.C") == 0.5
    assert "field 'controller.C'" in str(rec[0].message)
    # Warned once: a later set() does not repeat it.
    with warnings.catch_warnings():
        warnings.simplefilter("error", gs.ScenarioWarning)
        sc.set("robots.count", 50)


def test_bad_keys_and_values_raise_scenario_error_with_the_clis_message(cli):
    sc = gs.Scenario.builtin("door")
    for assignment in ("controller.torque.nope=1", "robots.count=-3", "robots.count=abc", "physics.dt_s=0",
                       "controller.type=wobble"):
        with pytest.raises(gs.ScenarioError) as e:
            sc.set(assignment)  # the --set form: the message names the same source
        assert isinstance(e.value, ValueError) and isinstance(e.value, gs.Error)
        want = cli_error(cli, "run", "door", "--out", "/nonexistent/never-written", "--set", assignment)
        assert str(e.value) == want, assignment
    for key, value in (("robots.count", -3), ("robots.count", "abc"), ("controller.torque.C", float("nan")),
                       ("no.such.key", 1)):
        with pytest.raises(gs.ScenarioError, match=key.replace(".", r"\.")):
            sc.set(key, value)
    assert sc.overrides == [] and sc.robot_count == 144  # unchanged by the failures
    with pytest.raises(ValueError, match="cannot write"):
        sc.set("robots.count", object())


def test_load_and_file_errors(cli, scratch):
    path = scratch / "mine.toml"
    path.write_text(gs.Scenario.builtin("line").set("robots.count", 50).to_toml())
    sc = gs.Scenario.load(path)
    assert sc.robot_count == 50 and sc.controller_type == "line" and sc.source == str(path)
    bad = scratch / "bad.toml"
    bad.write_text("[robots]\ncount = 12\nradius = 0.2\n")
    with pytest.raises(gs.ScenarioError) as e:
        gs.Scenario.load(bad)
    assert str(e.value) == cli_error(cli, "run", bad, "--out", scratch / "never")
    assert "bad.toml:3" in str(e.value) and "robots.radius" in str(e.value)
    with pytest.raises(gs.ScenarioError, match="missing.toml"):
        gs.Scenario.load(scratch / "missing.toml")
    with pytest.raises(gs.ScenarioError, match="unknown scenario"):
        gs.Scenario.builtin("nope")
    with pytest.raises(gs.ScenarioError, match="inline:1: "):
        gs.Scenario.from_toml("[robots\n", "inline")


def test_update_checks_together():
    sc = gs.Scenario.builtin("door")
    # var_min_m2 must stay below var_max_m2: one at a time would pass through a bad state.
    sc.update({"controller.hysteresis.var_max_m2": 1.5, "controller.hysteresis.var_min_m2": 1.0})
    assert sc.get("controller.hysteresis.var_max_m2") == 1.5
