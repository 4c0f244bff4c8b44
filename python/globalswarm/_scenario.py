# SPDX-License-Identifier: MIT
"""Scenarios: the constant description of a simulation, built-in or from a TOML file."""

import math
import numbers
import os
import tomllib
import warnings

from . import _core

__all__ = ["Scenario", "ScenarioWarning", "scenarios"]


class ScenarioWarning(UserWarning):
    """A setting that was read but is written in an older form (the message names the new key),
    or that the scenario does not read. The text is the one `globalswarm run` prints after
    'warning:' ("SOURCE:LINE: field 'KEY': MESSAGE")."""


def scenarios():
    """The names of the built-in scenarios, one per task of the paper (as `globalswarm scenarios
    --names`)."""
    return [name for name, _ in _core.builtin_scenarios()]


def _toml_value(value):
    """A Python value as the text of a TOML value, as it would be written after --set KEY=."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)  # shortest round-trip form: the value is read back bit for bit
    if isinstance(value, str):
        out = ['"']
        for ch in value:
            if ch == '"' or ch == "\\":
                out.append("\\" + ch)
            elif ord(ch) < 0x20 or ord(ch) == 0x7F:
                out.append("\\u%04x" % ord(ch))
            else:
                out.append(ch)
        out.append('"')
        return "".join(out)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if hasattr(value, "tolist"):  # numpy scalars and arrays
        return _toml_value(value.tolist())
    raise ValueError(f"cannot write {value!r} ({type(value).__name__}) as a scenario value: "
                     "give a bool, int, float, str or a list of them")


def _emit(messages, seen, stacklevel):
    for text in messages:
        if text not in seen:
            warnings.warn(text, ScenarioWarning, stacklevel=stacklevel + 1)


class Scenario:
    """A scenario: the workspace, the robots, the object, the physics, the controller and its
    settings, the duration, the seed and the noise (docs/scenarios.md lists every key, with its
    unit in its name).

    Make one with Scenario.builtin(name), Scenario.load(path) or Scenario.from_toml(text); change
    it with set(), which applies the same checks and gives the same messages as the command line's
    --set. Old flat keys (e.g. "controller.C", now "controller.torque.C") are still read, with a
    ScenarioWarning naming the new key.
    """

    __slots__ = ("_handle",)

    def __init__(self, handle):
        """Use Scenario.builtin(), Scenario.load() or Scenario.from_toml()."""
        if not isinstance(handle, _core.ScenarioHandle):
            raise TypeError("use Scenario.builtin(name), Scenario.load(path) or Scenario.from_toml(text)")
        self._handle = handle

    @classmethod
    def _made(cls, handle):
        _emit(handle.warnings, (), 3)
        return cls(handle)

    @classmethod
    def builtin(cls, name):
        """The built-in scenario `name` (see scenarios()). ScenarioError for an unknown name."""
        return cls._made(_core.ScenarioHandle.builtin(str(name)))

    @classmethod
    def load(cls, path):
        """A scenario from a TOML file (e.g. a run folder's scenario.toml). ScenarioError naming
        the file, line and key for bad content; an unreadable file raises ScenarioError too."""
        return cls._made(_core.ScenarioHandle.load(os.fspath(path)))

    @classmethod
    def from_toml(cls, text, source="<string>"):
        """A scenario from TOML text; `source` names it in messages."""
        return cls._made(_core.ScenarioHandle.from_toml(str(text), str(source)))

    def set(self, key, value=None):
        """Sets one key, e.g. set("controller.torque.C", 0.5) or set("robots.count", 400), with
        the checks and messages of --set. `key` may also be one "KEY=VALUE" string, exactly as
        --set takes it. Values: bool, int, float (written in shortest round-trip form), str, or a
        list of them. Raises ScenarioError and leaves the scenario unchanged for a bad key or
        value; warns (ScenarioWarning) for an old key. Returns self, so calls chain."""
        if value is None:
            if "=" not in str(key):
                raise ValueError("set(key, value), or set('KEY=VALUE') as --set takes it")
            assignment = str(key)
        else:
            assignment = f"{key}={_toml_value(value)}"
        self._replace(self._handle.with_overrides([assignment]))
        return self

    def update(self, settings):
        """Sets several keys at once, {key: value, ...}, checked together (as several --set
        options are): use it when the keys depend on each other (var_min_m2 < var_max_m2).
        Returns self."""
        self._replace(self._handle.with_overrides([f"{k}={_toml_value(v)}" for k, v in settings.items()]))
        return self

    def _replace(self, handle):
        _emit(handle.warnings, set(self._handle.warnings), 3)
        self._handle = handle

    def apply_calibration(self, path):
        """Sets kilobot.speed_mps, kilobot.response_time_s and physics.object_ground_friction from a
        calibration.toml (gs.fit(...).save(path) or `globalswarm fit --out`), each that the fit
        identified, as `globalswarm run --calibration` does. Returns the log, one line per value
        applied. Raises Error naming the file, line and key for a bad file."""
        handle, log = _core.apply_calibration(self._handle, os.fspath(path))
        self._replace(handle)
        return log

    def copy(self):
        """An independent copy (set() on it leaves this one unchanged)."""
        return Scenario(self._handle)

    def to_toml(self, all_keys=False):
        """The fully resolved scenario as TOML, in the current key names (what a run folder's
        scenario.toml holds). all_keys=True writes every key of every table."""
        return self._handle.to_toml(all_keys)

    def get(self, key):
        """The resolved value of one key, e.g. get("controller.torque.C") -> 0.625. KeyError for
        a key the scenario does not have."""
        node = tomllib.loads(self.to_toml(all_keys=True))
        for part in str(key).split("."):
            if not isinstance(node, dict) or part not in node:
                raise KeyError(key)
            node = node[part]
        return node

    def to_dict(self):
        """Every key and value as nested dicts (from to_toml(all_keys=True))."""
        return tomllib.loads(self.to_toml(all_keys=True))

    name = property(lambda self: self._handle.name, doc="The scenario's name (e.g. 'door').")
    description = property(lambda self: self._handle.description, doc="Its one-paragraph description.")
    robot_count = property(lambda self: self._handle.robot_count, doc="Number of robots.")
    dt_s = property(lambda self: self._handle.dt_s, doc="Physics step, s.")
    duration_s = property(lambda self: self._handle.duration_s, doc="run.duration_s, s.")
    seed = property(lambda self: self._handle.seed, doc="run.seed.")
    input = property(lambda self: self._handle.input,
                     doc="'force' (a global force u on every robot) or 'lights' (the kilobot rig's light mask).")
    controller_type = property(lambda self: self._handle.controller_type,
                               doc="The task law: mean, torque, orientation, translation, line, pose-naive or pose.")
    source = property(lambda self: self._handle.source, doc="'builtin:NAME', a path, or the from_toml source.")
    overrides = property(lambda self: list(self._handle.overrides),
                         doc="The KEY=VALUE overrides applied on top of the source, in order.")
    warnings = property(lambda self: list(self._handle.warnings),
                        doc="The warnings of the current resolution, as text.")

    def __repr__(self):
        return (f"Scenario({self.name!r}, source={self.source!r}, overrides={self.overrides!r}, "
                f"controller={self.controller_type!r}, robots={self.robot_count}, input={self.input!r})")
