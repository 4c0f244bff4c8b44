// SPDX-License-Identifier: MIT
// globalswarm.fit: `globalswarm fit RECORDING` as a function (the GIL released while it runs).
#include <fmt/format.h>
#include <glog/logging.h>

#include <cmath>

#include "bindings.h"
#include "core/atomic_file.h"
#include "core/calibration.h"
#include "core/recording.h"
#include "fit/fit.h"

namespace gs::python {
namespace {

py::object opt(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::object(py::none()); }

py::dict value(const CalibratedValue& v) {
  py::dict d;
  d["value"] = opt(v.value);
  d["sd"] = opt(v.sd);
  d["status"] = v.status;
  return d;
}

py::dict fit(const std::string& recording, const ScenarioHandle& base, bool fit_object, double window_s, int jobs,
             bool change_segments) {
  if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("globalswarm");
  fit::FitOptions o;
  o.fit_object = fit_object;
  o.window_s = window_s;
  o.change_segments = change_segments;
  if (jobs < 0) throw py::value_error("jobs must be >= 0 (0 = one per core)");
  o.jobs = jobs;
  fit::FitResult r;
  {
    py::gil_scoped_release nogil;
    const Recording rec = read_recording(recording);
    r = fit::fit_recording(rec, base.scenario, o);
  }
  r.calibration.recording = recording;
  const Calibration& c = r.calibration;
  py::dict d;
  d["speed_mps"] = value(c.speed_mps);
  d["response_time_s"] = value(c.response_time_s);
  d["has_object"] = c.has_object;
  d["ground_friction"] = value(c.ground_friction);
  d["residual_rms_m"] = c.residual_rms_m;
  d["samples"] = c.samples;
  d["segments"] = c.segments;
  d["time_span_s"] = c.time_span_s;
  d["object_residual_rms_m"] = c.object_residual_rms_m;
  d["object_samples"] = c.object_samples;
  d["recording"] = c.recording;
  d["messages"] = r.messages;
  d["toml"] = to_toml(c);
  return d;
}

}  // namespace

void bind_fit(py::module_& m) {
  m.def("fit", &fit, py::arg("recording"), py::arg("scenario"), py::arg("fit_object") = true, py::arg("window_s") = 4.0,
        py::arg("jobs") = 0, py::arg("change_segments") = false);
  m.def(
      "write_text_atomic", [](const std::string& path, const std::string& text) { write_file_atomic(path, text); },
      py::arg("path"), py::arg("text"), "Writes text to path through a temporary file and a rename.");
  m.def(
      "apply_calibration",
      [](const ScenarioHandle& h, const std::string& path) {
        // The same edit as `run --calibration`, expressed as overrides so that the handle stays
        // reproducible from its text and overrides.
        Scenario s = h.scenario;
        const std::string log = apply_calibration(read_calibration(path), path, s);
        std::vector<std::string> sets;
        auto num = [](double x) { return fmt::format("{}", x); };
        if (s.kilobot.speed_mps != h.scenario.kilobot.speed_mps)
          sets.push_back("kilobot.speed_mps=" + num(s.kilobot.speed_mps));
        if (s.kilobot.response_time_s != h.scenario.kilobot.response_time_s)
          sets.push_back("kilobot.response_time_s=" + num(s.kilobot.response_time_s));
        if (s.physics.object_ground_friction != h.scenario.physics.object_ground_friction)
          sets.push_back("physics.object_ground_friction=" + num(s.physics.object_ground_friction));
        ScenarioHandle out = h.with_overrides(sets);
        out.scenario.calibration_file = s.calibration_file;
        return py::make_tuple(out, log);
      },
      py::arg("scenario"), py::arg("path"));
}

}  // namespace gs::python
