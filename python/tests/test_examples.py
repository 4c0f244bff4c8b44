# SPDX-License-Identifier: MIT
"""The examples run, and do what they say."""

import os
import pathlib
import re
import subprocess
import sys

import numpy as np

import globalswarm as gs

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


def run_example(name, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_door_custom_controller_turns_the_door():
    out = run_example("door_custom_controller.py", "--duration", 30)
    m = re.search(r"door angle (-?[\d.]+) deg -> (-?[\d.]+) deg", out)
    assert m, out
    start, end = float(m.group(1)), float(m.group(2))
    assert start == 90.0
    assert end < 60.0, out  # turned by more than 30 deg


def test_seed_study_plots_a_png(scratch):
    png = scratch / "seeds.png"
    out = run_example("seed_study.py", "--seeds", 3, "--duration", 5, "--out", png)
    assert "3 seeds" in out
    img = gs.read_png(png)
    assert img.shape[:2] == (400, 700)
    assert len(np.unique(img.reshape(-1, img.shape[2]), axis=0)) > 10  # lines, text, not a blank page
