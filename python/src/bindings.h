// SPDX-License-Identifier: MIT
// What the binding's source files share: the module's exception types, the scenario object the
// Python package wraps, and conversions between Python values and the core's Vec2 and Pose.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "core/sanity.h"
#include "core/scenario.h"

namespace gs::python {

namespace py = pybind11;

/// A bad scenario key or value, or a scenario that cannot start (robots that do not fit): raised
/// in Python as globalswarm.ScenarioError with the message the CLI prints after "error:".
struct ScenarioFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Creates globalswarm.Error, ScenarioError and SimulationError in `m` and translates the core's
/// exceptions to them (gs::SimulationError keeps its step and body as attributes).
void register_errors(py::module_& m);

/// Runs `f`, turning a gs::Error other than a SimulationError into a ScenarioFailure.
template <class F>
auto scenario_call(F&& f) -> decltype(f());

/// The resolved scenario and what reproduces it: the base TOML (a built-in's text or a file's)
/// with its source name, and the --set overrides applied on top, in order.
struct ScenarioHandle {
  std::string text;
  std::string source;
  std::vector<std::string> overrides;
  Scenario scenario;
  std::vector<std::string> warnings;  ///< of the load that made this handle, as ScenarioWarning::text()

  /// A new handle with `more` appended to the overrides (the same checks and messages as --set).
  ScenarioHandle with_overrides(const std::vector<std::string>& more) const;
};

/// A Python sequence of two numbers (tuple, list, numpy array of shape (2,)) as a Vec2; ValueError
/// naming `what` otherwise.
Vec2 to_vec2(const py::handle& h, const char* what);
/// (x_m, y_m, theta_rad) as a Pose; ValueError otherwise.
Pose to_pose(const py::handle& h, const char* what);
inline py::tuple from_vec2(Vec2 v) { return py::make_tuple(v.x, v.y); }
inline py::tuple from_pose(const Pose& p) { return py::make_tuple(p.x_m, p.y_m, p.theta_rad); }

void bind_scenario(py::module_& m);
void bind_world(py::module_& m);
void bind_run(py::module_& m);
void bind_controllers(py::module_& m);
void bind_images(py::module_& m);
void bind_fit(py::module_& m);

template <class F>
auto scenario_call(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const SimulationError&) {
    throw;  // an unstable start state: globalswarm.SimulationError
  } catch (const Error& e) {
    throw ScenarioFailure(e.what());
  }
}

}  // namespace gs::python
