// SPDX-License-Identifier: MIT
// globalswarm.run: run_scenario() on the scenario the CLI would resolve from the same arguments,
// keeping the trajectory and robots rows as columns (numpy arrays) instead of (or besides) files.
#include <fmt/format.h>

#include <cmath>

#include "bindings.h"
#include "core/run.h"

namespace gs::python {
namespace {

// robots.csv's rows (step,t_s,id,x_m,y_m,rho), every run.robots_every steps, as run_scenario
// writes them.
class RobotsCollector : public RunObserver {
 public:
  explicit RobotsCollector(int every) : every_(every) {}
  void on_step(const World& w) override {
    if (w.step_index() % every_ != 0) return;
    const auto pos = w.robot_positions();
    const auto rho = w.contact_set();
    for (std::size_t i = 0; i < pos.size(); ++i) {
      step.push_back(w.step_index());
      t_s.push_back(w.time_s());
      id.push_back(std::int64_t(i));
      x_m.push_back(pos[i].x);
      y_m.push_back(pos[i].y);
      rho_.push_back(rho[i]);
    }
  }
  std::vector<std::int64_t> step, id, rho_;
  std::vector<double> t_s, x_m, y_m;

 private:
  int every_;
};

template <class T>
py::array_t<T> array(const std::vector<T>& v) {
  py::array_t<T> a(py::ssize_t(v.size()));
  if (!v.empty()) std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

template <class T, class F>
py::array_t<T> column(const std::vector<TrajectoryRow>& rows, F f) {
  py::array_t<T> a(py::ssize_t(rows.size()));
  T* d = a.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) d[i] = f(rows[i]);
  return a;
}

py::dict trajectory_columns(const std::vector<TrajectoryRow>& rows) {
  const double nan = std::nan("");
  py::dict d;
  d["step"] = column<std::int64_t>(rows, [](const TrajectoryRow& r) { return r.step; });
  d["t_s"] = column<double>(rows, [](const TrajectoryRow& r) { return r.t_s; });
  py::list mode;
  for (const auto& r : rows) mode.append(py::str(to_string(r.mode)));
  d["mode"] = mode;
  d["object_x_m"] = column<double>(rows, [](const TrajectoryRow& r) { return r.object.x_m; });
  d["object_y_m"] = column<double>(rows, [](const TrajectoryRow& r) { return r.object.y_m; });
  d["object_theta_rad"] = column<double>(rows, [](const TrajectoryRow& r) { return r.object.theta_rad; });
  d["mean_x_m"] = column<double>(rows, [](const TrajectoryRow& r) { return r.swarm.mean_m.x; });
  d["mean_y_m"] = column<double>(rows, [](const TrajectoryRow& r) { return r.swarm.mean_m.y; });
  d["var_x_m2"] = column<double>(rows, [](const TrajectoryRow& r) { return r.swarm.var_x_m2; });
  d["var_y_m2"] = column<double>(rows, [](const TrajectoryRow& r) { return r.swarm.var_y_m2; });
  d["cov_xy_m2"] = column<double>(rows, [](const TrajectoryRow& r) { return r.swarm.cov_xy_m2; });
  d["goal_x_m"] = column<double>(rows, [](const TrajectoryRow& r) { return r.goal_m.x; });
  d["goal_y_m"] = column<double>(rows, [](const TrajectoryRow& r) { return r.goal_m.y; });
  d["u_x_N"] = column<double>(rows, [](const TrajectoryRow& r) { return r.u_N.x; });
  d["u_y_N"] = column<double>(rows, [](const TrajectoryRow& r) { return r.u_N.y; });
  d["n_contact"] = column<std::int64_t>(rows, [](const TrajectoryRow& r) { return r.n_contact; });
  d["torque_input_Nm"] = column<double>(rows, [](const TrajectoryRow& r) { return r.torque_input_Nm; });
  d["torque_contact_Nm"] = column<double>(rows, [](const TrajectoryRow& r) { return r.torque_contact_Nm; });
  d["target_theta_rad"] = column<double>(rows, [](const TrajectoryRow& r) { return r.target_theta_rad; });
  d["line_a"] = column<double>(rows, [nan](const TrajectoryRow& r) { return r.has_line ? r.line.a : nan; });
  d["line_b"] = column<double>(rows, [nan](const TrajectoryRow& r) { return r.has_line ? r.line.b : nan; });
  d["line_c"] = column<double>(rows, [nan](const TrajectoryRow& r) { return r.has_line ? r.line.c : nan; });
  d["vmean_x_mps"] = column<double>(rows, [](const TrajectoryRow& r) { return r.swarm.mean_velocity_mps.x; });
  d["vmean_y_mps"] = column<double>(rows, [](const TrajectoryRow& r) { return r.swarm.mean_velocity_mps.y; });
  d["light_mask"] = column<std::int64_t>(rows, [](const TrajectoryRow& r) { return std::int64_t(r.light_mask); });
  return d;
}

py::dict run(const ScenarioHandle& h, std::optional<unsigned long long> seed, std::optional<double> duration_s,
             std::optional<std::string> out, bool quiet) {
  // The overrides `globalswarm run --seed S --duration D` adds, formatted as it formats them.
  std::vector<std::string> sets;
  if (seed) sets.push_back(fmt::format("run.seed={}", *seed));
  if (duration_s) {
    if (!std::isfinite(*duration_s) || *duration_s < 0)
      throw py::value_error(fmt::format("duration_s must be a finite number >= 0, got {}", *duration_s));
    sets.push_back(fmt::format("run.duration_s={}", *duration_s));
  }
  const ScenarioHandle resolved = sets.empty() ? h : h.with_overrides(sets);
  const Scenario& s = resolved.scenario;
  RobotsCollector robots(s.run.robots_every);
  RunOptions opt;
  opt.out_dir = out.value_or("");
  opt.quiet = quiet;
  opt.keep_rows = true;
  opt.observers.push_back(&robots);
  RunResult r;
  {
    py::gil_scoped_release nogil;
    r = run_scenario(s, opt);
  }
  py::dict d;
  d["trajectory"] = trajectory_columns(r.rows);
  py::dict rb;
  rb["step"] = array(robots.step);
  rb["t_s"] = array(robots.t_s);
  rb["id"] = array(robots.id);
  rb["x_m"] = array(robots.x_m);
  rb["y_m"] = array(robots.y_m);
  rb["rho"] = array(robots.rho_);
  d["robots"] = rb;
  d["summary"] = r.summary.dump();
  d["scenario_toml"] = to_toml(s);
  return d;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("duration_s") = py::none(),
        py::arg("out") = py::none(), py::arg("quiet") = true,
        "Runs a ScenarioHandle to the end (the GIL released); columns as numpy arrays, summary as JSON text.");
  m.attr("TRAJECTORY_COLUMNS") = std::string(kTrajectoryColumns);
}

}  // namespace gs::python
