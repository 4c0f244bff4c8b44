# SPDX-License-Identifier: MIT
"""gs.fit against `globalswarm fit`: the same calibration from the same simulated recording."""

import pytest

import globalswarm as gs

# 8 robots under a light program N, E, S, W, NE, SW, SE, NW (5 s each), heading noise 0.1 rad:
# free motion for stage 1, recorded at 10 Hz.
RECORDING_SETS = ["robots.count=8", "robots.layout=grid", "robots.grid_x0_m=0.3", "robots.grid_y0_m=0.35",
                  "robots.grid_columns=4", "robots.grid_pitch_m=0.3", "kilobot.program_masks=[1,4,16,64,2,32,8,128]",
                  "kilobot.program_period_s=5.0", "kilobot.speed_mps=0.008"]


def record(cli, scratch):
    """The recording of RECORDING_SETS (60 s) in scratch/rec, made by the CLI."""
    rec = scratch / "rec"
    args = ["run", "kilobot", "--duration", 60, "--quiet", "--out", scratch / "run", "--record", rec]
    for s in RECORDING_SETS:
        args += ["--set", s]
    cli(*args)
    return rec


def test_fit_recovers_the_speed_as_the_cli_does(cli, scratch):
    rec = record(cli, scratch)
    cli("fit", rec, "--no-object", "--quiet", "--out", scratch / "cli.toml")
    cal = gs.fit(rec, fit_object=False)
    assert cal.to_toml() == (scratch / "cli.toml").read_text()
    assert cal.speed_mps == pytest.approx(0.008, rel=0.03)
    assert cal.speed_mps_sd is not None and 0 < cal.speed_mps_sd < 0.1 * cal.speed_mps
    assert cal.speed_mps_status == "fitted"
    assert cal.response_time_s == pytest.approx(0.5, rel=0.25)
    assert cal.samples > 0 and cal.segments >= 4 and cal.residual_rms_m < 0.01
    assert cal.ground_friction is None and cal.recording == str(rec)
    cal.save(scratch / "py.toml")
    assert (scratch / "py.toml").read_text() == cal.to_toml()
    sc = gs.Scenario.builtin("kilobot")
    log = sc.apply_calibration(scratch / "py.toml")
    assert "speed_mps" in log
    assert sc.get("kilobot.speed_mps") == cal.speed_mps  # bit for bit
    assert sc.get("kilobot.response_time_s") == cal.response_time_s


def test_fit_change_segments_as_the_cli_does(cli, scratch):
    rec = record(cli, scratch)
    cli("fit", rec, "--no-object", "--change-segments", "--quiet", "--out", scratch / "cli.toml")
    cal = gs.fit(rec, fit_object=False, change_segments=True)
    assert cal.to_toml() == (scratch / "cli.toml").read_text()
    assert cal.speed_mps == pytest.approx(0.008, rel=0.03)
    assert cal.segments >= 4
    # The two stage-1 paths are different fits of the same data.
    assert cal.speed_mps != gs.fit(rec, fit_object=False).speed_mps


def test_fit_errors(scratch):
    with pytest.raises(gs.Error, match="robots.csv"):
        gs.fit(scratch)  # an empty folder
