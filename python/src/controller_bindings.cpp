// SPDX-License-Identifier: MIT
// globalswarm.controllers: the pure laws of the paper's eqs. (4)-(9), as in core/controllers,
// for controllers written in Python. Points are (x_m, y_m) tuples, poses (x_m, y_m, theta_rad),
// lines (a, b, c) for a x + b y + c = 0 (c in m).
#include "bindings.h"
#include "core/controllers/hysteresis.h"
#include "core/controllers/line.h"
#include "core/controllers/orientation.h"
#include "core/controllers/pd.h"
#include "core/controllers/torque.h"
#include "core/controllers/translation.h"

namespace gs::python {
namespace {

Line to_line(const py::handle& h) {
  if (!PySequence_Check(h.ptr()) || PySequence_Size(h.ptr()) != 3) {
    PyErr_Clear();
    throw py::value_error("line must be three numbers (a, b, c) of a x + b y + c = 0, c in m");
  }
  auto s = py::reinterpret_borrow<py::sequence>(h);
  return {py::float_(s[0]).cast<double>(), py::float_(s[1]).cast<double>(), py::float_(s[2]).cast<double>()};
}

}  // namespace

void bind_controllers(py::module_& parent) {
  py::module_ m = parent.def_submodule("controllers", "The pure laws of eqs. (4)-(9).");
  m.def(
      "pd_force",
      [](py::handle goal, py::handle mean, py::handle vmean, double kp, double kd) {
        return from_vec2(
            pd_force(to_vec2(goal, "goal_m"), to_vec2(mean, "mean_m"), to_vec2(vmean, "vmean_mps"), kp, kd));
      },
      py::arg("goal_m"), py::arg("mean_m"), py::arg("vmean_mps"), py::arg("kp_N_per_m"), py::arg("kd_N_s_per_m"),
      "Eq. (4): u = K_p (goal - mean) - K_d vmean, the force (N) on every robot, as (u_x_N, u_y_N).\n"
      "goal_m, mean_m: (x, y) in m; vmean_mps: (x, y) in m/s; kp_N_per_m in N/m; kd_N_s_per_m in N s/m.");
  m.def(
      "torque_goal",
      [](py::handle pivot, double theta, double C_m) {
        return from_vec2(torque_goal(to_vec2(pivot, "pivot_m"), theta, C_m));
      },
      py::arg("pivot_m"), py::arg("theta_rad"), py::arg("C_m"),
      "Eq. (5), measured from the door's pivot: goal = pivot + C_m (cos theta, sin theta), m.\n"
      "pivot_m: (x, y) in m; theta_rad: the door's major-axis angle from +x; C_m: the push point's distance "
      "from the pivot, m (controller.torque.C times the door length).");
  m.def(
      "torque_goal_original",
      [](py::handle com, double theta, double L, double C_m) {
        return from_vec2(torque_goal_original(to_vec2(com, "com_m"), theta, L, C_m));
      },
      py::arg("com_m"), py::arg("theta_rad"), py::arg("length_m"), py::arg("C_m"),
      "The original simulation's variant of eq. (5), from the door's centre of mass with the lateral angle "
      "atan2(0.5 m, L/2): goal = COM + (C_m - L/2) (cos(theta - a), sin(theta - a)), m.");
  m.def(
      "orientation_goal",
      [](py::handle obj, double goal_theta, double k, double clamp) {
        return from_vec2(orientation_goal(to_pose(obj, "object"), goal_theta, k, clamp));
      },
      py::arg("object"), py::arg("goal_theta_rad"), py::arg("k_orient_m_per_rad"), py::arg("clamp_m") = 0.0,
      "Eq. (6): goal = O + K_orient (O_theta - goal_theta) (cos O_theta, sin O_theta), m; the offset limited "
      "to +-clamp_m when clamp_m > 0. object: (x_m, y_m, theta_rad).");
  m.def(
      "orientation_goal_sided",
      [](py::handle obj, double goal_theta, py::handle mean, double k, double clamp) {
        return from_vec2(orientation_goal_sided(to_pose(obj, "object"), goal_theta, to_vec2(mean, "mean_m"), k, clamp));
      },
      py::arg("object"), py::arg("goal_theta_rad"), py::arg("mean_m"), py::arg("k_orient_m_per_rad"),
      py::arg("clamp_m") = 0.0,
      "Eq. (6) for a swarm on either side of the object: the offset's sign from the side of the major axis "
      "the swarm mean (mean_m, m) is on; the axis error wrapped to (-pi/2, pi/2]. Returns the goal, m.");
  m.def(
      "orientation_goal_fixed_point",
      [](py::handle obj, double goal_theta, double along, double across) {
        return from_vec2(orientation_goal_fixed_point(to_pose(obj, "object"), goal_theta, along, across));
      },
      py::arg("object"), py::arg("goal_theta_rad"), py::arg("along_m") = 6.0, py::arg("across_m") = 4.0,
      "The bang-bang law behind the data of Fig. 3: goal = O + s (-along cos O_theta, -across sin O_theta), "
      "s = sign(goal_theta - pi/2); m.");
  m.def(
      "translation_goal",
      [](py::handle obj, double goal_theta, double k_tau, double push_dir, double clamp) {
        return from_vec2(translation_goal(to_pose(obj, "object"), goal_theta, k_tau, push_dir, clamp));
      },
      py::arg("object"), py::arg("goal_theta_rad"), py::arg("k_tau_m_per_rad"), py::arg("push_dir_rad"),
      py::arg("clamp_m") = 0.0,
      "Eq. (7) for a push along push_dir_rad (from +x): goal = O + K_tau (O_theta - goal_theta) perp(d), m, the "
      "axis error wrapped to (-pi/2, pi/2]; the offset limited to +-clamp_m when clamp_m > 0.");
  m.def(
      "nearest_point",
      [](py::handle line, py::handle o) { return from_vec2(nearest_point(to_line(line), to_vec2(o, "point_m"))); },
      py::arg("line"), py::arg("point_m"),
      "Eq. (8): the point of the line a x + b y + c = 0 nearest to point_m, (x, y) in m.");
  m.def(
      "perpendicular_angle", [](py::handle line, double near) { return perpendicular_angle(to_line(line), near); },
      py::arg("line"), py::arg("near_rad"),
      "The major-axis angle (rad) perpendicular to the line (along its normal), chosen within pi/2 of near_rad.");
  m.def(
      "line_goal_paper",
      [](py::handle obj, py::handle line, double goal_theta, double kp, double k_tau) {
        return from_vec2(line_goal_paper(to_pose(obj, "object"), to_line(line), goal_theta, kp, k_tau));
      },
      py::arg("object"), py::arg("line"), py::arg("goal_theta_rad"), py::arg("k_line"), py::arg("k_tau_m_per_rad"),
      "Eq. (9) as printed: goal = O + K_p (O - P) + K_tau sgn(O - P) (goal_theta - O_theta), m, with P from eq. (8) "
      "and sgn per coordinate. k_line: K_p, m per m.");
  m.def(
      "line_goal_original",
      [](py::handle obj, py::handle line, double goal_theta, double kp, double ko, double clamp) {
        return from_vec2(line_goal_original(to_pose(obj, "object"), to_line(line), goal_theta, kp, ko, clamp));
      },
      py::arg("object"), py::arg("line"), py::arg("goal_theta_rad"), py::arg("k_line"), py::arg("k_o_m_per_rad"),
      py::arg("clamp_m"),
      "The original simulation's line-following law behind Fig. 5 (both terms along the long axis), m.");
  m.def("next_regather", &next_regather, py::arg("regathering"), py::arg("var_x_m2"), py::arg("var_y_m2"),
        py::arg("var_max_m2"), py::arg("var_min_m2"), py::arg("extra_trigger") = false,
        "Hysteresis variance control: while regathering, go on until both variances (m^2) are below var_min_m2; "
        "otherwise start when either exceeds var_max_m2 or on extra_trigger. Returns the next regather flag.");
}

}  // namespace gs::python
