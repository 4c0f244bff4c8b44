// SPDX-License-Identifier: MIT
// render_frame (a World drawn as `globalswarm render` draws the same state of a saved run), PNG
// input and output, and the golden comparator, on numpy uint8 arrays (h, w, 3 or 4).
#include <fmt/format.h>

#include <cstring>
#include <thread>

#include "bindings.h"
#include "core/run.h"
#include "render/gl_context.h"
#include "render/image/compare.h"
#include "render/image/image.h"
#include "render/renderer.h"
#include "render/run_source.h"
#include "world_handle.h"

namespace gs::python {
namespace {

using U8Array = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

py::array_t<std::uint8_t> to_array(const render::Image& img) {
  py::array_t<std::uint8_t> a({py::ssize_t(img.height), py::ssize_t(img.width), py::ssize_t(img.channels)});
  std::memcpy(a.mutable_data(), img.pixels.data(), img.pixels.size());
  return a;
}

render::Image to_image(const py::handle& h, const char* what) {
  py::array arr = py::array::ensure(h);
  if (!arr) throw py::value_error(fmt::format("{}: not an array or a path", what));
  if (!py::isinstance<py::array_t<std::uint8_t>>(arr))
    throw py::value_error(
        fmt::format("{}: dtype must be uint8 (0-255), got {}", what, py::str(arr.dtype()).cast<std::string>()));
  if (arr.ndim() != 3 || (arr.shape(2) != 3 && arr.shape(2) != 4))
    throw py::value_error(
        fmt::format("{}: shape must be (height, width, 3 or 4), got {}", what,
                    py::str(py::tuple(py::cast(std::vector<py::ssize_t>(arr.shape(), arr.shape() + arr.ndim()))))
                        .cast<std::string>()));
  U8Array c = U8Array::ensure(arr);
  render::Image img;
  img.height = int(c.shape(0));
  img.width = int(c.shape(1));
  img.channels = int(c.shape(2));
  img.pixels.assign(c.data(), c.data() + c.size());
  return img;
}

// One Renderer per thread (a GL context is current in the thread that made it), made on first use
// and kept for the life of the process; backend changes make a new one.
render::Renderer& renderer_for(render::GlBackend backend) {
  // Never deleted: a context torn down at interpreter exit can outlive the GL library.
  thread_local render::Renderer* r = nullptr;
  thread_local render::GlBackend made_for = render::GlBackend::automatic;
  if (r == nullptr || made_for != backend) {
    r = new render::Renderer(render::RendererOptions{backend, 4});
    made_for = backend;
  }
  return *r;
}

py::array_t<std::uint8_t> render_frame(const WorldHandle& h, std::pair<int, int> size, const std::string& gl, bool text,
                                       bool trails) {
  render::ViewSettings view;
  view.width_px = size.first;
  view.height_px = size.second;
  if (view.width_px < 16 || view.height_px < 16 || view.width_px > 16384 || view.height_px > 16384)
    throw py::value_error(
        fmt::format("size must be (width, height) within 16..16384 px, got ({}, {})", size.first, size.second));
  view.draw_text = text;
  view.draw_trails = trails;
  const render::GlBackend backend = render::parse_gl_backend(gl);
  const render::FrameRecord rec = render::frame_record(trajectory_row(*h.world));
  const std::vector<render::RobotSample> robots = render::robot_samples(*h.world);
  const render::Scene scene = render::build_scene(h.geometry, rec, robots, h.trails);
  render::Image img;
  {
    py::gil_scoped_release nogil;
    img = renderer_for(backend).render(scene, view);
  }
  return to_array(img);
}

}  // namespace

void bind_images(py::module_& m) {
  m.def("render_frame", &render_frame, py::arg("world"), py::arg("size") = std::make_pair(1280, 720),
        py::arg("gl") = "auto", py::arg("text") = true, py::arg("trails") = true);
  m.def(
      "read_png", [](const std::string& path) { return to_array(render::read_png(path)); }, py::arg("path"));
  m.def(
      "write_png",
      [](const std::string& path, py::handle image, int zlib_level) {
        render::write_png(path, to_image(image, "image"), zlib_level);
      },
      py::arg("path"), py::arg("image"), py::arg("zlib_level") = 6);
  py::class_<render::CompareResult>(m, "CompareResult",
                                    "The golden comparator's verdict and metrics (true when passed).")
      .def_readonly("passed", &render::CompareResult::passed,
                    "The verdict: identical, or within max_delta and max_fraction.")
      .def_readonly("identical", &render::CompareResult::identical, "Identical RGB pixels.")
      .def_readonly("same_size", &render::CompareResult::same_size, "Both images have the same size.")
      .def_readonly("rms", &render::CompareResult::rms, "RMS of the RGB channel differences, 0-255 units.")
      .def_readonly("max_delta", &render::CompareResult::max_delta, "Largest per-channel difference, 0-255.")
      .def_readonly("max_x", &render::CompareResult::max_x, "x (px) of the first pixel with max_delta; -1 if none.")
      .def_readonly("max_y", &render::CompareResult::max_y, "y (px, row 0 = top) of that pixel; -1 if none.")
      .def_readonly("max_channel", &render::CompareResult::max_channel, "Its channel: 0 = R, 1 = G, 2 = B; -1 if none.")
      .def_readonly("differing_pixels", &render::CompareResult::differing_pixels, "Pixels with any RGB difference.")
      .def_readonly("above_tolerance", &render::CompareResult::above_tolerance,
                    "Pixels whose difference exceeds max_delta.")
      .def_readonly("differing_fraction", &render::CompareResult::differing_fraction,
                    "differing_pixels / (width * height).")
      .def_readonly("message", &render::CompareResult::message,
                    "A multi-line report: the verdict, the metrics and, on failure, a map of where the images differ.")
      .def("__bool__", [](const render::CompareResult& r) { return r.passed; })
      .def("__repr__", [](const render::CompareResult& r) {
        return fmt::format("CompareResult(passed={}, identical={}, max_delta={}, differing_pixels={}, rms={:.4g})",
                           r.passed ? "True" : "False", r.identical ? "True" : "False", r.max_delta, r.differing_pixels,
                           r.rms);
      });
  m.def(
      "compare",
      [](py::handle actual, py::handle expected, int max_delta, double max_fraction) {
        if (max_delta < 0 || max_delta > 255) throw py::value_error("max_delta must be within 0..255");
        if (!(max_fraction >= 0 && max_fraction <= 1)) throw py::value_error("max_fraction must be within 0..1");
        return render::compare(to_image(actual, "actual"), to_image(expected, "expected"),
                               render::CompareOptions{max_delta, max_fraction});
      },
      py::arg("actual"), py::arg("expected"), py::arg("max_delta") = 2, py::arg("max_fraction") = 0.001);
  m.def(
      "diff_image",
      [](py::handle actual, py::handle expected, int max_delta, double max_fraction) {
        return to_array(render::diff_image(to_image(actual, "actual"), to_image(expected, "expected"),
                                           render::CompareOptions{max_delta, max_fraction}));
      },
      py::arg("actual"), py::arg("expected"), py::arg("max_delta") = 2, py::arg("max_fraction") = 0.001);
}

}  // namespace gs::python
