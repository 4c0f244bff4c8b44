// SPDX-License-Identifier: MIT
// The scenario: built-in or from a file, with --set overrides, and its resolved TOML.
//
// A handle keeps the base text and the overrides rather than only the resolved Scenario, so that
// every change goes through load_scenario_text() with all overrides at once: the same checks,
// messages and warnings as `globalswarm run SCENARIO --set ...`, and gs.run() resolves exactly
// the Scenario that the CLI resolves from the same arguments.
#include <fmt/format.h>

#include "bindings.h"
#include "core/input_limits.h"

namespace gs::python {
namespace {

std::vector<std::string> warning_texts(const ScenarioWarnings& w) {
  std::vector<std::string> out;
  for (const auto& x : w) out.push_back(x.text());
  return out;
}

ScenarioHandle make_handle(std::string text, std::string source, std::vector<std::string> overrides) {
  ScenarioHandle h;
  ScenarioWarnings w;
  h.scenario = scenario_call([&] { return load_scenario_text(text, source, overrides, &w); });
  h.text = std::move(text);
  h.source = std::move(source);
  h.overrides = std::move(overrides);
  h.warnings = warning_texts(w);
  return h;
}

ScenarioHandle builtin(const std::string& name) {
  for (const auto& b : builtin_scenarios())
    if (name == b.name) return make_handle(b.toml, std::string("builtin:") + b.name, {});
  std::string names;
  for (const auto& b : builtin_scenarios()) names += std::string(names.empty() ? "" : ", ") + b.name;
  throw ScenarioFailure(fmt::format("unknown scenario '{}': not a built-in ({})", name, names));
}

ScenarioHandle from_file(const std::string& path) {
  // The file's own checks and messages first (missing, too large, empty), then its text is kept.
  scenario_call([&] {
    ScenarioWarnings ignored;
    return load_scenario_file(path, {}, &ignored);
  });
  return make_handle(scenario_call([&] { return read_text_file(path); }), path, {});
}

const char* input_name(RobotInput i) { return i == RobotInput::lights ? "lights" : "force"; }

}  // namespace

ScenarioHandle ScenarioHandle::with_overrides(const std::vector<std::string>& more) const {
  std::vector<std::string> all = overrides;
  all.insert(all.end(), more.begin(), more.end());
  return make_handle(text, source, std::move(all));
}

void bind_scenario(py::module_& m) {
  m.def(
      "builtin_scenarios",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& b : builtin_scenarios()) out.emplace_back(b.name, b.summary);
        return out;
      },
      "The built-in scenarios as (name, summary) pairs, one per task of the paper.");

  py::class_<ScenarioHandle>(m, "ScenarioHandle",
                             "The resolved scenario behind globalswarm.Scenario (use that class instead).")
      .def_static("builtin", &builtin, py::arg("name"))
      .def_static("load", &from_file, py::arg("path"))
      .def_static(
          "from_toml", [](const std::string& text, const std::string& source) { return make_handle(text, source, {}); },
          py::arg("text"), py::arg("source"))
      .def("with_overrides", &ScenarioHandle::with_overrides, py::arg("overrides"))
      .def(
          "to_toml",
          [](const ScenarioHandle& h, bool all_keys) {
            return to_toml(h.scenario, all_keys ? TomlKeys::all : TomlKeys::read);
          },
          py::arg("all_keys") = false)
      .def_readonly("source", &ScenarioHandle::source)
      .def_readonly("overrides", &ScenarioHandle::overrides)
      .def_readonly("warnings", &ScenarioHandle::warnings)
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario.name; })
      .def_property_readonly("description", [](const ScenarioHandle& h) { return h.scenario.description; })
      .def_property_readonly("robot_count", [](const ScenarioHandle& h) { return h.scenario.robots.count; })
      .def_property_readonly("dt_s", [](const ScenarioHandle& h) { return h.scenario.physics.dt_s; })
      .def_property_readonly("duration_s", [](const ScenarioHandle& h) { return h.scenario.run.duration_s; })
      .def_property_readonly("seed", [](const ScenarioHandle& h) { return h.scenario.run.seed; })
      .def_property_readonly("input", [](const ScenarioHandle& h) { return input_name(h.scenario.physics.input); })
      .def_property_readonly("controller_type", [](const ScenarioHandle& h) {
        return std::string(to_string(h.scenario.controller.type));
      });
}

}  // namespace gs::python
