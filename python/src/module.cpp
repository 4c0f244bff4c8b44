// SPDX-License-Identifier: MIT
// globalswarm._core: the compiled half of the globalswarm package (python/globalswarm/ is the
// other half, which turns these plain values into pandas DataFrames, warnings and classes).
#include "bindings.h"
#include "core/version.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "The compiled part of the globalswarm package; import globalswarm instead.";
  m.attr("__version__") = gs::kVersion;
  gs::python::register_errors(m);
  gs::python::bind_scenario(m);
  gs::python::bind_world(m);
  gs::python::bind_run(m);
  gs::python::bind_controllers(m);
  gs::python::bind_images(m);
  gs::python::bind_fit(m);
}
