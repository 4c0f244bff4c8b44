# SPDX-License-Identifier: MIT
"""globalswarm: steering robot swarms with one global input, from Python.

The simulator, the controllers, the fit and the renderer of the globalswarm toolkit (Shahrokhi &
Becker, "Object Manipulation and Position Control Using a Swarm With Global Inputs", CASE 2016),
with a real 2-D physics engine (Box2D) underneath. Every quantity is in SI units and named as in
the CSV files the command line writes (``t_s``, ``mean_x_m``, ``u_x_N``, ...).

    import globalswarm as gs
    sc = gs.Scenario.builtin("door")
    sc.set("controller.torque.C", 0.5)
    run = gs.run(sc, seed=1, duration_s=10.0)
    run.trajectory            # pandas.DataFrame with the trajectory.csv columns

    w = gs.World(sc, seed=1)
    while w.t_s < 10.0:
        st = w.stats()
        w.step(u=my_controller(st, w.object_pose))   # N, on every robot

Errors: a bad key or value raises ScenarioError (with the CLI's message), a simulation that stops
itself raises SimulationError (``.step``, ``.body``), a wrong argument raises ValueError.
"""

from . import _core
from ._core import Error, ScenarioError, SimulationError, Stats, CompareResult
from ._scenario import Scenario, ScenarioWarning, scenarios
from ._run import Run, run, TRAJECTORY_COLUMNS, ROBOTS_COLUMNS
from ._world import World
from ._images import render_frame, compare_images, diff_image, read_png, write_png
from ._fit import Calibration, fit
from . import controllers

__version__ = _core.__version__

__all__ = [
    "Error", "ScenarioError", "SimulationError", "ScenarioWarning",
    "Scenario", "scenarios",
    "Run", "run", "TRAJECTORY_COLUMNS", "ROBOTS_COLUMNS",
    "World", "Stats",
    "render_frame", "compare_images", "CompareResult", "diff_image", "read_png", "write_png",
    "Calibration", "fit",
    "controllers",
]
