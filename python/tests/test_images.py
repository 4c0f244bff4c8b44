# SPDX-License-Identifier: MIT
"""compare_images (the golden comparator) and PNG input/output on numpy arrays (no GL)."""

import numpy as np
import pytest

import globalswarm as gs


def picture():
    rng = np.random.default_rng(1)
    return rng.integers(0, 256, size=(40, 60, 3), dtype=np.uint8)


def test_compare_metrics_and_verdicts():
    a = picture()
    assert gs.compare_images(a, a.copy()).identical
    b = a.copy()
    b[5, 7, 1] = np.uint8((int(b[5, 7, 1]) + 2) % 256) if b[5, 7, 1] < 254 else b[5, 7, 1] - 2
    r = gs.compare_images(b, a)
    assert r.passed and not r.identical and r.max_delta == 2 and r.differing_pixels == 1
    assert (r.max_x, r.max_y, r.max_channel) == (7, 5, 1)
    assert r.rms == pytest.approx(np.sqrt(4 / (3 * 40 * 60)))
    c = a.copy()
    c[0:10, 0:10] = 255 - c[0:10, 0:10]
    r = gs.compare_images(c, a)
    assert not r.passed and not r and r.differing_pixels >= 90
    assert "differ" in r.message.lower() or "fail" in r.message.lower()
    assert not gs.compare_images(a[:20], a).passed  # sizes differ
    d = gs.diff_image(c, a)
    assert d.shape == a.shape and tuple(d[0, 0]) == (255, 0, 0)


def test_png_round_trip_and_paths(scratch):
    a = picture()
    gs.write_png(scratch / "a.png", a)
    assert np.array_equal(gs.read_png(scratch / "a.png"), a)
    assert gs.compare_images(scratch / "a.png", a).identical
    rgba = np.dstack([a, np.full(a.shape[:2], 255, np.uint8)])
    gs.write_png(scratch / "rgba.png", rgba)
    assert gs.read_png(scratch / "rgba.png").shape == (40, 60, 4)
    assert gs.compare_images(rgba, a).identical  # alpha is dropped


def test_bad_images():
    a = picture()
    with pytest.raises(ValueError, match="uint8"):
        gs.compare_images(a.astype(np.float32), a)
    with pytest.raises(ValueError, match="shape"):
        gs.compare_images(a[:, :, 0], a)
    with pytest.raises(gs.Error, match="nope.png"):
        gs.read_png("/nonexistent/nope.png")
