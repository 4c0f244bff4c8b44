# SPDX-License-Identifier: MIT
"""gs.fit: calibrating the kilobot model to a recording, as `globalswarm fit` does."""

import os

from . import _core
from ._run import _as_scenario

__all__ = ["Calibration", "fit"]


class Calibration:
    """What fit() measured: the fields of calibration.toml.

    speed_mps, response_time_s, ground_friction: the fitted values (m/s, s, the Coulomb
    coefficient), None when not identified; *_sd: their standard deviations; *_status: "fitted",
    "not identifiable: <reason>" or "not fitted". has_object: the recording had object data.
    residual_rms_m (m), samples, segments, time_span_s (s), object_residual_rms_m (m),
    object_samples: the fit's quality. recording: its folder. messages: what could not be
    identified, and why (the CLI's warnings; it then exits with code 3).
    """

    def __init__(self, d):
        for name in ("speed_mps", "response_time_s", "ground_friction"):
            setattr(self, name, d[name]["value"])
            setattr(self, name + "_sd", d[name]["sd"])
            setattr(self, name + "_status", d[name]["status"])
        for name in ("has_object", "residual_rms_m", "samples", "segments", "time_span_s",
                     "object_residual_rms_m", "object_samples", "recording", "messages"):
            setattr(self, name, d[name])
        self._toml = d["toml"]

    def to_toml(self):
        """The calibration.toml text, as `globalswarm fit --out` writes it."""
        return self._toml

    def save(self, path):
        """Writes calibration.toml to `path` atomically; `globalswarm run --calibration` and
        Scenario.apply_calibration read it."""
        _core.write_text_atomic(os.fspath(path), self._toml)

    def __repr__(self):
        def show(v, sd):
            return "None" if v is None else f"{v:.6g} (sd {sd:.2g})" if sd is not None else f"{v:.6g}"
        return (f"Calibration(speed_mps={show(self.speed_mps, self.speed_mps_sd)}, "
                f"response_time_s={show(self.response_time_s, self.response_time_s_sd)}, "
                f"ground_friction={show(self.ground_friction, self.ground_friction_sd)}, "
                f"samples={self.samples}, segments={self.segments})")


def fit(recording, scenario="kilobot", fit_object=True, window_s=4.0, jobs=0, change_segments=False):
    """Fits the kilobot model to a recording folder (robots.csv, lights.csv, [object.csv],
    [rig.toml]), as `globalswarm fit RECORDING --scenario SCENARIO` does: stage 1 the robots'
    speed (m/s) and response time (s) from free motion, stage 2 (fit_object) the object's ground
    friction by replaying the pushes. scenario (a Scenario, name or path) gives the masses and
    contacts. Stage 1 fits the free stretches of every robot (the default, as the CLI's), or with
    change_segments=True the light-change segments (`fit --change-segments`), each window_s
    seconds of free motion after a light change. jobs: threads (0 = one per core; the result does
    not depend on it). The GIL is released while it runs.

    Returns a Calibration. Raises Error naming the file, line and column for a bad recording, or
    when stage 1 has too few free-motion samples."""
    sc = _as_scenario(scenario)
    return Calibration(_core.fit(os.fspath(recording), sc._handle, bool(fit_object), float(window_s), int(jobs),
                                   bool(change_segments)))
