# SPDX-License-Identifier: MIT
"""The pure control laws of the paper's eqs. (4)-(9), the same functions the built-in
controllers use (core/controllers). Points are (x_m, y_m), poses (x_m, y_m, theta_rad) with
theta the major axis's angle from +x, lines (a, b, c) for a x + b y + c = 0 (c in m). Each returns
a point (m) or a force (N) as a tuple.

A door controller in two lines, eqs. (5) and (4) (what the built-in "torque" type computes with
its hysteresis off):

    goal = controllers.torque_goal(w.pivot_m, w.object_pose[2], C * L)
    u = controllers.pd_force(goal, st.mean, st.vmean, kp, kd)
"""

from ._core import controllers as _c

pd_force = _c.pd_force
torque_goal = _c.torque_goal
torque_goal_original = _c.torque_goal_original
orientation_goal = _c.orientation_goal
orientation_goal_sided = _c.orientation_goal_sided
orientation_goal_fixed_point = _c.orientation_goal_fixed_point
translation_goal = _c.translation_goal
nearest_point = _c.nearest_point
perpendicular_angle = _c.perpendicular_angle
line_goal_paper = _c.line_goal_paper
line_goal_original = _c.line_goal_original
next_regather = _c.next_regather

__all__ = ["pd_force", "torque_goal", "torque_goal_original", "orientation_goal", "orientation_goal_sided",
           "orientation_goal_fixed_point", "translation_goal", "nearest_point", "perpendicular_angle",
           "line_goal_paper", "line_goal_original", "next_regather"]
