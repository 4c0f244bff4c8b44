# SPDX-License-Identifier: MIT
"""render_frame against `globalswarm render`: the same pixels. Needs an OpenGL context (label gl)."""

import numpy as np
import pytest

import globalswarm as gs
from conftest import missing_capability


@pytest.fixture(scope="module")
def gl():
    try:
        gs.render_frame(gs.World("door"), size=(320, 180))
    except gs.Error as e:
        missing_capability("gl", f"no OpenGL context (OSMesa or EGL): {e}")


def test_render_frame_equals_the_clis_frame(gl, cli, scratch):
    run_dir, frames = scratch / "run", scratch / "frames"
    cli("run", "door", "--duration", 2, "--quiet", "--out", run_dir)
    cli("render", run_dir, "--out", frames, "--quiet")
    w = gs.World("door")
    first = gs.render_frame(w)
    assert first.dtype == np.uint8 and first.shape == (720, 1280, 3)
    assert np.array_equal(first, gs.read_png(frames / "frame_000000.png"))
    for _ in range(120):  # robots.csv every 10 steps: frame 12 is step 120
        w.step()
    frame = gs.render_frame(w)
    want = gs.read_png(frames / "frame_000012.png")
    assert np.array_equal(frame, want)
    result = gs.compare_images(frame, frames / "frame_000012.png")
    assert result.passed and result.identical and result.max_delta == 0
    # and it is not simply any frame: the start differs
    assert not gs.compare_images(first, want, max_delta=0, max_fraction=0.0).passed


def test_sizes_and_options(gl):
    w = gs.World("kilobot")
    img = gs.render_frame(w, size=(320, 200), text=False, trails=False)
    assert img.shape == (200, 320, 3) and img.dtype == np.uint8
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 3  # walls, floor, robots
    with pytest.raises(ValueError, match="16..16384"):
        gs.render_frame(w, size=(8, 8))
    with pytest.raises(ValueError, match="width, height"):
        gs.render_frame(w, size=720)
