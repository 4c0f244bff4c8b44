// SPDX-License-Identifier: MIT
// globalswarm.Error and its two kinds, and the translation of the core's exceptions to them.
#include <fmt/format.h>

#include "bindings.h"

namespace gs::python {
namespace {

PyObject* g_error = nullptr;
PyObject* g_scenario_error = nullptr;
PyObject* g_simulation_error = nullptr;

PyObject* new_exception(py::module_& m, const char* name, const char* doc, py::tuple bases) {
  const std::string full = std::string("globalswarm.") + name;
  PyObject* e = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases.ptr(), nullptr);
  if (e == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(e));
  return e;
}

}  // namespace

void register_errors(py::module_& m) {
  py::object exception = py::reinterpret_borrow<py::object>(PyExc_Exception);
  g_error = new_exception(m, "Error",
                          "A failed globalswarm operation: the message is the one the CLI prints after "
                          "'globalswarm: error:' (it names the file, line and field of bad input).",
                          py::make_tuple(exception));
  g_scenario_error =
      new_exception(m, "ScenarioError",
                    "A bad scenario key or value (the same checks and messages as --set), an unreadable scenario "
                    "file, or a scenario whose robots cannot be placed. Also a ValueError.",
                    py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError)));
  g_simulation_error =
      new_exception(m, "SimulationError",
                    "The simulation stopped itself: a NaN or infinite value, or a body that left the workspace. "
                    "Attributes: step (int, the step at which it was found) and body ('robot 12', 'object', "
                    "'swarm' or 'controller'). Also a RuntimeError.",
                    py::make_tuple(py::handle(g_error), py::handle(PyExc_RuntimeError)));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioFailure& e) {
      PyErr_SetString(g_scenario_error, e.what());
    } catch (const SimulationError& e) {
      py::object err = py::reinterpret_borrow<py::object>(g_simulation_error)(e.what());
      err.attr("step") = e.step();
      err.attr("body") = e.body();
      PyErr_SetObject(g_simulation_error, err.ptr());
    } catch (const Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });
}

Vec2 to_vec2(const py::handle& h, const char* what) {
  const auto bad = [&] {
    return py::value_error(fmt::format("{} must be two numbers (x, y), got {}", what, py::repr(h).cast<std::string>()));
  };
  if (!PySequence_Check(h.ptr()) || PyUnicode_Check(h.ptr()) || PySequence_Size(h.ptr()) != 2) {
    PyErr_Clear();
    throw bad();
  }
  auto seq = py::reinterpret_borrow<py::sequence>(h);
  try {
    return {py::float_(seq[0]).cast<double>(), py::float_(seq[1]).cast<double>()};
  } catch (const py::error_already_set&) {
    throw bad();
  }
}

Pose to_pose(const py::handle& h, const char* what) {
  const auto bad = [&] {
    return py::value_error(
        fmt::format("{} must be three numbers (x_m, y_m, theta_rad), got {}", what, py::repr(h).cast<std::string>()));
  };
  if (!PySequence_Check(h.ptr()) || PyUnicode_Check(h.ptr()) || PySequence_Size(h.ptr()) != 3) {
    PyErr_Clear();
    throw bad();
  }
  auto seq = py::reinterpret_borrow<py::sequence>(h);
  try {
    return {py::float_(seq[0]).cast<double>(), py::float_(seq[1]).cast<double>(), py::float_(seq[2]).cast<double>()};
  } catch (const py::error_already_set&) {
    throw bad();
  }
}

}  // namespace gs::python
