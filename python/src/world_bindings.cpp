// SPDX-License-Identifier: MIT
// globalswarm.World: one simulation stepped from Python, by the scenario's controller or by a
// global force / light mask the caller computes. Steps release the GIL.
#include "world_handle.h"

#include <fmt/format.h>

#include <cmath>

#include "core/run.h"
#include "render/run_source.h"

namespace gs::python {

WorldHandle::WorldHandle(py::object scenario, const ScenarioHandle& h, std::optional<unsigned long long> seed)
    : scenario_obj(std::move(scenario)) {
  const ScenarioHandle resolved = seed ? h.with_overrides({fmt::format("run.seed={}", *seed)}) : h;
  world = scenario_call([&] { return std::make_unique<World>(resolved.scenario); });
  geometry = render::scene_geometry(world->scenario());
  add_trail();
}

void WorldHandle::add_trail() {
  if (geometry.trail_every_steps > 0 && world->step_index() % geometry.trail_every_steps == 0)
    trails.add(render::frame_record(trajectory_row(*world)), geometry.trail_every_steps);
}

namespace {

bool lights_mode(const World& w) { return w.scenario().physics.input == RobotInput::lights; }

void step(WorldHandle& h, const py::object& u, const py::object& lights) {
  World& w = *h.world;
  if (!u.is_none() && !lights.is_none()) throw py::value_error("give u= or lights=, not both");
  if (!u.is_none()) {
    if (lights_mode(w))
      throw py::value_error(
          "u= is a global force, but this scenario is in lights mode (physics.input = \"lights\"): give lights=MASK");
    const Vec2 f = to_vec2(u, "u (N)");
    if (!std::isfinite(f.x) || !std::isfinite(f.y))
      throw py::value_error(fmt::format("u is not finite ({}, {}) N", f.x, f.y));
    py::gil_scoped_release nogil;
    w.step_with_force(f);
  } else if (!lights.is_none()) {
    if (!lights_mode(w))
      throw py::value_error(
          "lights= is a light mask, but this scenario is in force mode (physics.input = \"force\"): give u=(ux, uy)");
    if (!PyLong_Check(lights.ptr()) || PyBool_Check(lights.ptr()))
      throw py::value_error(
          fmt::format("lights must be an int mask 0..255, got {}", py::repr(lights).cast<std::string>()));
    const long mask = lights.cast<long>();
    if (mask < 0 || mask > 255) throw py::value_error(fmt::format("light mask {} is outside 0..255", mask));
    py::gil_scoped_release nogil;
    w.step_with_lights(int(mask));
  } else {
    py::gil_scoped_release nogil;
    w.step();
  }
  h.add_trail();
}

void steps(WorldHandle& h, long n) {
  if (n < 0) throw py::value_error("the number of steps must not be negative");
  py::gil_scoped_release nogil;
  for (long k = 0; k < n; ++k) {
    h.world->step();
    h.add_trail();
  }
}

py::array_t<double> xy_array(std::span<const Vec2> v) {
  py::array_t<double> a({py::ssize_t(v.size()), py::ssize_t(2)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    r(py::ssize_t(i), 0) = v[i].x;
    r(py::ssize_t(i), 1) = v[i].y;
  }
  return a;
}

// What the controller may measure in the current state (one step of World::measure()).
struct Stats {
  SwarmStats swarm;
  py::array_t<std::int64_t> rho;
  int n_contact = 0;
  double torque_input_Nm = 0, torque_contact_Nm = 0;
};

Stats stats(const WorldHandle& h) {
  const World& w = *h.world;
  Stats s;
  s.swarm = w.measurement().swarm;
  const auto rho = w.contact_set();
  s.rho = py::array_t<std::int64_t>(py::ssize_t(rho.size()));
  auto r = s.rho.mutable_unchecked<1>();
  for (std::size_t i = 0; i < rho.size(); ++i) r(py::ssize_t(i)) = rho[i];
  s.n_contact = w.n_contact();
  s.torque_input_Nm = w.torque_input_Nm();
  s.torque_contact_Nm = w.torque_contact_Nm();
  return s;
}

py::dict row_dict(const World& w) {
  const TrajectoryRow r = trajectory_row(w);
  const double nan = std::nan("");
  py::dict d;
  d["step"] = r.step;
  d["t_s"] = r.t_s;
  d["mode"] = std::string(to_string(r.mode));
  d["object_x_m"] = r.object.x_m;
  d["object_y_m"] = r.object.y_m;
  d["object_theta_rad"] = r.object.theta_rad;
  d["mean_x_m"] = r.swarm.mean_m.x;
  d["mean_y_m"] = r.swarm.mean_m.y;
  d["var_x_m2"] = r.swarm.var_x_m2;
  d["var_y_m2"] = r.swarm.var_y_m2;
  d["cov_xy_m2"] = r.swarm.cov_xy_m2;
  d["goal_x_m"] = r.goal_m.x;
  d["goal_y_m"] = r.goal_m.y;
  d["u_x_N"] = r.u_N.x;
  d["u_y_N"] = r.u_N.y;
  d["n_contact"] = r.n_contact;
  d["torque_input_Nm"] = r.torque_input_Nm;
  d["torque_contact_Nm"] = r.torque_contact_Nm;
  d["target_theta_rad"] = r.target_theta_rad;
  d["line_a"] = r.has_line ? r.line.a : nan;
  d["line_b"] = r.has_line ? r.line.b : nan;
  d["line_c"] = r.has_line ? r.line.c : nan;
  d["vmean_x_mps"] = r.swarm.mean_velocity_mps.x;
  d["vmean_y_mps"] = r.swarm.mean_velocity_mps.y;
  d["light_mask"] = r.light_mask >= 0 ? py::object(py::int_(r.light_mask)) : py::object(py::none());
  return d;
}

}  // namespace

void bind_world(py::module_& m) {
  py::class_<Stats>(m, "Stats",
                    "What a global-input controller may measure in one state: population statistics "
                    "(divided by N), the contact set rho_i of eq. (2) and the torques of eq. (2).")
      .def_property_readonly(
          "mean", [](const Stats& s) { return from_vec2(s.swarm.mean_m); }, "Swarm mean (mean_x_m, mean_y_m), m.")
      .def_property_readonly(
          "var", [](const Stats& s) { return py::make_tuple(s.swarm.var_x_m2, s.swarm.var_y_m2); },
          "Variances (var_x_m2, var_y_m2), m^2.")
      .def_property_readonly(
          "cov", [](const Stats& s) { return s.swarm.cov_xy_m2; }, "Covariance cov_xy_m2, m^2.")
      .def_property_readonly(
          "vmean", [](const Stats& s) { return from_vec2(s.swarm.mean_velocity_mps); },
          "Mean velocity (vmean_x_mps, vmean_y_mps), m/s.")
      .def_readonly("rho", &Stats::rho,
                    "rho_i of eq. (2) per robot: numpy int64 (n,), 1 when the robot touches the object or a "
                    "chain of robots that does, else 0.")
      .def_readonly("n_contact", &Stats::n_contact, "Number of robots with rho_i = 1.")
      .def_readonly("torque_input_Nm", &Stats::torque_input_Nm,
                    "Eq. (2) with the scenario controller's input u for this state, about the door's pivot or "
                    "the object's COM, N m (counter-clockwise positive).")
      .def_readonly("torque_contact_Nm", &Stats::torque_contact_Nm,
                    "Torque the robots' contact impulses delivered to the object in the last step, N m.")
      .def_property_readonly(
          "mean_x_m", [](const Stats& s) { return s.swarm.mean_m.x; }, "m")
      .def_property_readonly(
          "mean_y_m", [](const Stats& s) { return s.swarm.mean_m.y; }, "m")
      .def_property_readonly(
          "var_x_m2", [](const Stats& s) { return s.swarm.var_x_m2; }, "m^2")
      .def_property_readonly(
          "var_y_m2", [](const Stats& s) { return s.swarm.var_y_m2; }, "m^2")
      .def_property_readonly(
          "cov_xy_m2", [](const Stats& s) { return s.swarm.cov_xy_m2; }, "m^2")
      .def_property_readonly(
          "vmean_x_mps", [](const Stats& s) { return s.swarm.mean_velocity_mps.x; }, "m/s")
      .def_property_readonly(
          "vmean_y_mps", [](const Stats& s) { return s.swarm.mean_velocity_mps.y; }, "m/s")
      .def("__repr__", [](const Stats& s) {
        return fmt::format(
            "Stats(mean=({:.6g}, {:.6g}) m, var=({:.6g}, {:.6g}) m^2, cov={:.6g} m^2, "
            "vmean=({:.6g}, {:.6g}) m/s, n_contact={}, torque_input_Nm={:.6g}, torque_contact_Nm={:.6g})",
            s.swarm.mean_m.x, s.swarm.mean_m.y, s.swarm.var_x_m2, s.swarm.var_y_m2, s.swarm.cov_xy_m2,
            s.swarm.mean_velocity_mps.x, s.swarm.mean_velocity_mps.y, s.n_contact, s.torque_input_Nm,
            s.torque_contact_Nm);
      });

  py::class_<WorldHandle>(m, "World", py::dynamic_attr())
      .def(py::init([](py::object scenario, std::optional<unsigned long long> seed) {
             const auto& h = scenario.attr("_handle").cast<const ScenarioHandle&>();
             return std::make_unique<WorldHandle>(scenario, h, seed);
           }),
           py::arg("scenario"), py::arg("seed") = py::none())
      .def("step", &step, py::kw_only(), py::arg("u") = py::none(), py::arg("lights") = py::none(),
           "step(*, u=None, lights=None): one physics step (physics.dt_s). Without arguments the scenario's "
           "controller's input; u=(u_x_N, u_y_N): this global force, N, on every robot (force mode); "
           "lights=MASK: this light mask 0..255, bit 0 = N ... bit 7 = NW (lights mode). ValueError for a "
           "wrong shape, a NaN, or the wrong kind of input; SimulationError when the simulation stops itself. "
           "Releases the GIL.")
      .def("steps", &steps, py::arg("n"),
           "steps(n): n steps with the scenario's own controller, without returning to Python between them.")
      .def_property_readonly(
          "scenario", [](const WorldHandle& h) { return h.scenario_obj; }, "The Scenario it was made from.")
      .def_property_readonly(
          "t_s", [](const WorldHandle& h) { return h.world->time_s(); }, "Simulated time, s (step_index * dt_s).")
      .def_property_readonly(
          "step_index", [](const WorldHandle& h) { return h.world->step_index(); }, "Steps taken (0 at the start).")
      .def_property_readonly(
          "dt_s", [](const WorldHandle& h) { return h.world->scenario().physics.dt_s; }, "Physics step, s.")
      .def_property_readonly(
          "robot_count", [](const WorldHandle& h) { return h.world->robot_positions().size(); }, "Number of robots n.")
      .def_property_readonly(
          "robots_xy", [](const WorldHandle& h) { return xy_array(h.world->robot_positions()); },
          "Robot centres, numpy float64 (n, 2), m (a copy).")
      .def_property_readonly(
          "robots_v", [](const WorldHandle& h) { return xy_array(h.world->robot_velocities()); },
          "Robot velocities after the last step, numpy float64 (n, 2), m/s (a copy).")
      .def_property_readonly(
          "object_pose",
          [](const WorldHandle& h) -> py::object {
            if (!h.world->measurement().has_object) return py::none();
            return from_pose(h.world->measurement().object);
          },
          "The object's pose (x_m, y_m, theta_rad): centre of mass, m, and major-axis angle "
          "from +x, rad (unwrapped); None without an object.")
      .def_property_readonly(
          "pivot_m",
          [](const WorldHandle& h) -> py::object {
            if (h.world->scenario().object.kind != ObjectKind::door) return py::none();
            return from_vec2(h.world->measurement().pivot_m);
          },
          "The door's hinge point (x, y), m; None for other objects.")
      .def_property_readonly(
          "light_mask",
          [](const WorldHandle& h) -> py::object {
            if (h.world->light_mask() < 0) return py::none();
            return py::int_(h.world->light_mask());
          },
          "Lights mode: the mask the scenario's controller (or program) chose for the next step "
          "(bit 0 = N ... bit 7 = NW); None in force mode.")
      .def("stats", &stats,
           "What a global-input controller may measure now: a Stats with mean (m), var (m^2), cov (m^2), "
           "vmean (m/s), rho (numpy int64 per robot), n_contact, torque_input_Nm, torque_contact_Nm.")
      .def(
          "goal", [](const WorldHandle& h) { return from_vec2(h.world->command().goal_m); },
          "The scenario controller's goal for the swarm mean in the current state, (x, y) m. Pure: the "
          "controller decided after the last step; asking changes nothing.")
      .def(
          "command",
          [](const WorldHandle& h) {
            const Command& c = h.world->command();
            py::dict d;
            d["goal_x_m"] = c.goal_m.x;
            d["goal_y_m"] = c.goal_m.y;
            d["u_x_N"] = c.u_N.x;
            d["u_y_N"] = c.u_N.y;
            d["mode"] = std::string(to_string(c.mode));
            d["force_on"] = c.force_on;
            d["target_theta_rad"] = c.target_theta_rad;
            return d;
          },
          "The scenario controller's decision for the current state: goal_x_m, goal_y_m (m), u_x_N, u_y_N (N), "
          "mode, force_on, target_theta_rad (rad, NaN: none).")
      .def(
          "row", [](const WorldHandle& h) { return row_dict(*h.world); },
          "The current state as one trajectory.csv row: a dict with its columns (NaN or None for empty cells).");
}

}  // namespace gs::python
