# SPDX-License-Identifier: MIT
# Type stubs of the globalswarm package (SI units throughout; names as in the CSV columns).
import os
from typing import Any, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt
import pandas as pd

from . import controllers as controllers

__version__: str

Vec2 = Tuple[float, float]
Pose = Tuple[float, float, float]
PathLike = Union[str, os.PathLike[str]]
ImageLike = Union[npt.NDArray[np.uint8], PathLike]
ScenarioLike = Union["Scenario", str, os.PathLike[str]]
TomlValue = Union[bool, int, float, str, Sequence[Any]]

TRAJECTORY_COLUMNS: Tuple[str, ...]
ROBOTS_COLUMNS: Tuple[str, ...]

class Error(Exception):
    """A failed globalswarm operation, with the CLI's message (file, line and field of bad input)."""

class ScenarioError(Error, ValueError):
    """A bad scenario key or value (the checks and messages of --set), or an unreadable scenario."""

class SimulationError(Error, RuntimeError):
    """The simulation stopped itself (NaN, or a body left the workspace)."""
    step: int
    """The step at which it was found."""
    body: str
    """'robot N', 'object', 'swarm' or 'controller'."""

class ScenarioWarning(UserWarning):
    """An old key (the message names the new one), or a setting the scenario does not read."""

def scenarios() -> list[str]:
    """The built-in scenario names, one per task of the paper."""

class Scenario:
    """The constant description of a simulation; change it with set() (the checks of --set)."""
    @classmethod
    def builtin(cls, name: str) -> Scenario:
        """The built-in scenario `name`; ScenarioError for an unknown one."""
    @classmethod
    def load(cls, path: PathLike) -> Scenario:
        """A scenario from a TOML file; ScenarioError naming file, line and key."""
    @classmethod
    def from_toml(cls, text: str, source: str = ...) -> Scenario:
        """A scenario from TOML text; `source` names it in messages."""
    def set(self, key: str, value: Optional[TomlValue] = ...) -> Scenario:
        """set("controller.torque.C", 0.5) or set("KEY=VALUE"); ScenarioError leaves it unchanged."""
    def update(self, settings: Mapping[str, TomlValue]) -> Scenario:
        """Several keys at once, checked together."""
    def apply_calibration(self, path: PathLike) -> str:
        """Applies a calibration.toml as `run --calibration` does; returns the log."""
    def copy(self) -> Scenario:
        """An independent copy."""
    def to_toml(self, all_keys: bool = ...) -> str:
        """The fully resolved scenario as TOML (a run folder's scenario.toml)."""
    def get(self, key: str) -> Any:
        """The resolved value of one key; KeyError for an unknown key."""
    def to_dict(self) -> dict[str, Any]:
        """Every key and value as nested dicts."""
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def robot_count(self) -> int: ...
    @property
    def dt_s(self) -> float:
        """Physics step, s."""
    @property
    def duration_s(self) -> float:
        """run.duration_s, s."""
    @property
    def seed(self) -> int: ...
    @property
    def input(self) -> str:
        """'force' or 'lights'."""
    @property
    def controller_type(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def overrides(self) -> list[str]: ...
    @property
    def warnings(self) -> list[str]: ...

class Run:
    """What a run folder holds, in memory."""
    trajectory: pd.DataFrame
    """The trajectory.csv columns; light_mask is Int64 (<NA> in force mode)."""
    robots: pd.DataFrame
    """The robots.csv columns: step, t_s (s), id, x_m, y_m (m), rho."""
    summary: dict[str, Any]
    """summary.json."""
    scenario: Scenario
    """The resolved scenario the run used."""
    out: Optional[str]
    """The run folder written, or None."""

def run(scenario: ScenarioLike, seed: Optional[int] = ..., duration_s: Optional[float] = ...,
        out: Optional[PathLike] = ..., quiet: bool = ...) -> Run:
    """`globalswarm run` as a function (bit-identical trajectory; the GIL released)."""

class Stats:
    """What a global-input controller may measure in one state."""
    @property
    def mean(self) -> Vec2:
        """(mean_x_m, mean_y_m), m."""
    @property
    def var(self) -> Vec2:
        """(var_x_m2, var_y_m2), m^2 (population)."""
    @property
    def cov(self) -> float:
        """cov_xy_m2, m^2."""
    @property
    def vmean(self) -> Vec2:
        """(vmean_x_mps, vmean_y_mps), m/s."""
    rho: npt.NDArray[np.int64]
    """rho_i of eq. (2) per robot, 0 or 1, shape (n,)."""
    n_contact: int
    torque_input_Nm: float
    """Eq. (2) with the scenario controller's u, N m."""
    torque_contact_Nm: float
    """Torque of the robots' contacts in the last step, N m."""
    mean_x_m: float
    mean_y_m: float
    var_x_m2: float
    var_y_m2: float
    cov_xy_m2: float
    vmean_x_mps: float
    vmean_y_mps: float

class World:
    """One simulation stepped from Python; steps release the GIL."""
    def __init__(self, scenario: ScenarioLike, seed: Optional[int] = ...) -> None: ...
    def step(self, *, u: Optional[Union[Sequence[float], npt.NDArray[np.float64]]] = ...,
             lights: Optional[int] = ...) -> None:
        """One step: the controller's input, u=(u_x_N, u_y_N) N on every robot, or lights=MASK (0..255)."""
    def steps(self, n: int) -> None:
        """n steps with the scenario's controller."""
    def stats(self) -> Stats:
        """What a controller may measure now."""
    def goal(self) -> Vec2:
        """The scenario controller's goal for the current state, m (pure)."""
    def command(self) -> dict[str, Any]:
        """The scenario controller's decision: goal_x_m, goal_y_m, u_x_N, u_y_N, mode, force_on, target_theta_rad."""
    def row(self) -> dict[str, Any]:
        """The current state as a trajectory.csv row."""
    @property
    def scenario(self) -> Scenario: ...
    @property
    def t_s(self) -> float:
        """Simulated time, s."""
    @property
    def step_index(self) -> int: ...
    @property
    def dt_s(self) -> float:
        """Physics step, s."""
    @property
    def robot_count(self) -> int: ...
    @property
    def robots_xy(self) -> npt.NDArray[np.float64]:
        """Robot centres (n, 2), m."""
    @property
    def robots_v(self) -> npt.NDArray[np.float64]:
        """Robot velocities (n, 2), m/s."""
    @property
    def object_pose(self) -> Optional[Pose]:
        """(x_m, y_m, theta_rad), or None without an object."""
    @property
    def pivot_m(self) -> Optional[Vec2]:
        """The door's hinge, m, or None."""
    @property
    def light_mask(self) -> Optional[int]:
        """Lights mode: the mask chosen for the next step; None in force mode."""

class CompareResult:
    """The comparator's verdict and metrics; true when passed."""
    passed: bool
    identical: bool
    same_size: bool
    rms: float
    """RMS of the RGB channel differences, 0-255."""
    max_delta: int
    """Largest per-channel difference, 0-255."""
    max_x: int
    max_y: int
    max_channel: int
    differing_pixels: int
    above_tolerance: int
    differing_fraction: float
    message: str
    def __bool__(self) -> bool: ...

def render_frame(world: World, size: Tuple[int, int] = ..., gl: str = ..., text: bool = ...,
                 trails: bool = ...) -> npt.NDArray[np.uint8]:
    """The world drawn as `globalswarm render` draws it: uint8 (height, width, 3)."""
def compare_images(actual: ImageLike, expected: ImageLike, max_delta: int = ...,
                   max_fraction: float = ...) -> CompareResult:
    """The golden comparator on arrays or PNG paths."""
def diff_image(actual: ImageLike, expected: ImageLike, max_delta: int = ...,
               max_fraction: float = ...) -> npt.NDArray[np.uint8]:
    """Where two images differ, in red on the greyed expected image."""
def read_png(path: PathLike) -> npt.NDArray[np.uint8]:
    """A PNG as uint8 (height, width, 3 or 4)."""
def write_png(path: PathLike, image: npt.NDArray[np.uint8], zlib_level: int = ...) -> None:
    """Writes a PNG atomically."""

class Calibration:
    """What fit() measured (calibration.toml)."""
    speed_mps: Optional[float]
    speed_mps_sd: Optional[float]
    speed_mps_status: str
    response_time_s: Optional[float]
    response_time_s_sd: Optional[float]
    response_time_s_status: str
    ground_friction: Optional[float]
    ground_friction_sd: Optional[float]
    ground_friction_status: str
    has_object: bool
    residual_rms_m: float
    samples: int
    segments: int
    time_span_s: float
    object_residual_rms_m: float
    object_samples: int
    recording: str
    messages: list[str]
    def to_toml(self) -> str:
        """calibration.toml, as `globalswarm fit --out` writes it."""
    def save(self, path: PathLike) -> None:
        """Writes calibration.toml atomically."""

def fit(recording: PathLike, scenario: ScenarioLike = ..., fit_object: bool = ..., window_s: float = ...,
        jobs: int = ..., change_segments: bool = ...) -> Calibration:
    """`globalswarm fit RECORDING` as a function (the GIL released)."""
