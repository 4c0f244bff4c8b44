# SPDX-License-Identifier: MIT
"""gs.World: one simulation, stepped from Python."""

from . import _core
from ._run import _as_scenario

__all__ = ["World"]


class World(_core.World):
    """The mutable state of one simulation of a Scenario (the constant description).

    World(scenario, seed=None): scenario is a Scenario, a built-in name or a .toml path; seed
    overrides run.seed (the random layout and the noise). The start state is measured and the
    scenario's controller has chosen its first input, as in `globalswarm run`.

    step() advances one physics step (physics.dt_s) with the scenario's own controller;
    step(u=(ux, uy)) with the global force u (N, on every robot) instead (force mode);
    step(lights=mask) with that light mask (0..255, bit 0 = N, 1 = NE, 2 = E, ... 7 = NW)
    instead (lights mode). A wrong kind of input, a NaN force or a wrong shape raises ValueError;
    a simulation that stops itself raises SimulationError (.step, .body). Steps release the GIL.

    After each step the scenario's controller still decides, so goal() and command() always say
    what it would do in the current state (calling them changes nothing).

    Attributes: t_s (s), step_index, dt_s (s), robot_count, robots_xy (numpy float64 (n, 2), m),
    robots_v (numpy float64 (n, 2), m/s), object_pose ((x_m, y_m, theta_rad), or None without an
    object), pivot_m (the door's hinge, m, or None), light_mask (lights mode: the mask the
    controller chose for the next step, else None), scenario.
    """

    def __init__(self, scenario, seed=None):
        """World(scenario, seed=None); see the class docstring."""
        if seed is not None and (isinstance(seed, bool) or int(seed) != seed or seed < 0):
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
        super().__init__(_as_scenario(scenario), None if seed is None else int(seed))

    def __repr__(self):
        return (f"World({self.scenario.name!r}, step_index={self.step_index}, t_s={self.t_s:.6g}, "
                f"robots={self.robot_count})")
