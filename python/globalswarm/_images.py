# SPDX-License-Identifier: MIT
"""Frames of a World, PNG files and the golden-image comparator, on numpy arrays."""

import os

from . import _core

__all__ = ["render_frame", "compare_images", "diff_image", "read_png", "write_png"]


def render_frame(world, size=(1280, 720), gl="auto", text=True, trails=True):
    """The current state of `world` drawn as `globalswarm render` draws the same state of the
    saved run: numpy uint8 array (height, width, 3), RGB, row 0 at the top. The pixels equal the
    CLI's frame of that step (same scene, same renderer, the trails of the steps so far).

    size: (width, height) in px, 16..16384. gl: "auto" (OSMesa, else EGL), "osmesa" or "egl".
    text: draw the text band and its overlay. trails: draw the mean's and the object's trails.
    Raises Error when no OpenGL context can be made. One renderer is kept per thread.
    """
    if not isinstance(world, _core.World):
        raise TypeError(f"render_frame() takes a globalswarm.World, got {type(world).__name__}")
    try:
        w, h = size
    except (TypeError, ValueError):
        raise ValueError(f"size must be (width, height) in px, got {size!r}") from None
    return _core.render_frame(world, (int(w), int(h)), str(gl), bool(text), bool(trails))


def _image(x):
    if isinstance(x, (str, os.PathLike)):
        return _core.read_png(os.fspath(x))
    return x


def compare_images(actual, expected, max_delta=2, max_fraction=0.001):
    """The golden comparator (`globalswarm compare-images`): `actual` against `expected`, each a
    numpy uint8 array (height, width, 3 or 4) or a PNG path. Passes when the RGB pixels are
    identical, or when no channel differs by more than max_delta (0-255) and at most
    max_fraction of the pixels differ. Returns a CompareResult (true when passed) with rms,
    max_delta, differing_pixels, differing_fraction, ... and a message explaining a failure."""
    return _core.compare(_image(actual), _image(expected), int(max_delta), float(max_fraction))


def diff_image(actual, expected, max_delta=2, max_fraction=0.001):
    """A picture of where two images differ: the expected image greyed, pixels beyond max_delta
    in bright red, those within it in pale red. numpy uint8 (height, width, 3)."""
    return _core.diff_image(_image(actual), _image(expected), int(max_delta), float(max_fraction))


def read_png(path):
    """A PNG file as a numpy uint8 array (height, width, 3), or 4 channels when it has alpha.
    Raises Error naming the file for a missing or corrupt PNG."""
    return _core.read_png(os.fspath(path))


def write_png(path, image, zlib_level=6):
    """Writes a numpy uint8 array (height, width, 3 or 4) as a PNG, atomically (a temporary file
    and a rename). zlib_level 0 (none) .. 9 (smallest)."""
    _core.write_png(os.fspath(path), image, int(zlib_level))
