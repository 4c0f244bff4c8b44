# SPDX-License-Identifier: MIT
# Type stubs of globalswarm.controllers: the pure laws of eqs. (4)-(9). Points (x_m, y_m), poses
# (x_m, y_m, theta_rad), lines (a, b, c) of a x + b y + c = 0 (c in m).
from typing import Sequence, Tuple

Vec2 = Tuple[float, float]
Point = Sequence[float]

def pd_force(goal_m: Point, mean_m: Point, vmean_mps: Point, kp_N_per_m: float, kd_N_s_per_m: float) -> Vec2:
    """Eq. (4): u = K_p (goal - mean) - K_d vmean, N."""
def torque_goal(pivot_m: Point, theta_rad: float, C_m: float) -> Vec2:
    """Eq. (5): pivot + C_m (cos theta, sin theta), m."""
def torque_goal_original(com_m: Point, theta_rad: float, length_m: float, C_m: float) -> Vec2:
    """The original simulation's eq. (5), from the COM, m."""
def orientation_goal(object: Point, goal_theta_rad: float, k_orient_m_per_rad: float, clamp_m: float = ...) -> Vec2:
    """Eq. (6), m."""
def orientation_goal_sided(object: Point, goal_theta_rad: float, mean_m: Point, k_orient_m_per_rad: float,
                           clamp_m: float = ...) -> Vec2:
    """Eq. (6) with the sign from the swarm's side, m."""
def orientation_goal_fixed_point(object: Point, goal_theta_rad: float, along_m: float = ...,
                                 across_m: float = ...) -> Vec2:
    """The bang-bang law behind Fig. 3's data, m."""
def translation_goal(object: Point, goal_theta_rad: float, k_tau_m_per_rad: float, push_dir_rad: float,
                     clamp_m: float = ...) -> Vec2:
    """Eq. (7) for a push along push_dir_rad, m."""
def nearest_point(line: Point, point_m: Point) -> Vec2:
    """Eq. (8): the line's point nearest to point_m, m."""
def perpendicular_angle(line: Point, near_rad: float) -> float:
    """The axis angle perpendicular to the line, within pi/2 of near_rad, rad."""
def line_goal_paper(object: Point, line: Point, goal_theta_rad: float, k_line: float,
                    k_tau_m_per_rad: float) -> Vec2:
    """Eq. (9) as printed, m."""
def line_goal_original(object: Point, line: Point, goal_theta_rad: float, k_line: float, k_o_m_per_rad: float,
                       clamp_m: float) -> Vec2:
    """The original simulation's line law behind Fig. 5, m."""
def next_regather(regathering: bool, var_x_m2: float, var_y_m2: float, var_max_m2: float, var_min_m2: float,
                  extra_trigger: bool = ...) -> bool:
    """Hysteresis variance control: the next regather flag."""
