// SPDX-License-Identifier: MIT
#include "core/camera_rig.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/error.h"

namespace gs {
namespace {

std::string num(double x) { return fmt::format("{}", x); }

long line_of(const toml::node& n) { return long(n.source().begin.line); }

double number(const toml::node& n, const std::string& file, const std::string& key, double lo, double hi) {
  double v;
  if (auto f = n.as_floating_point()) v = f->get();
  else if (auto i = n.as_integer()) v = double(i->get());
  else input_error(file, line_of(n), key, "expected a number");
  if (!std::isfinite(v)) input_error(file, line_of(n), key, "must be finite (found nan or inf)");
  if (v < lo || v > hi) input_error(file, line_of(n), key, fmt::format("{} is out of range [{}, {}]", v, lo, hi));
  return v;
}

const toml::array& array_of(const toml::node& n, const std::string& file, const std::string& key, std::size_t lo,
                            std::size_t hi, const char* what) {
  auto* a = n.as_array();
  if (!a) input_error(file, line_of(n), key, std::string("expected an array of ") + what);
  if (a->size() < lo || a->size() > hi)
    input_error(file, line_of(n), key, fmt::format("expected {}, found {} values", what, a->size()));
  return *a;
}

}  // namespace

const char* to_string(RobotPolarity p) {
  switch (p) {
    case RobotPolarity::automatic:
      return "auto";
    case RobotPolarity::dark:
      return "dark";
    case RobotPolarity::light:
      return "light";
  }
  return "?";
}

bool is_convex_quad(const std::array<std::array<double, 2>, 4>& p, double min_area) {
  int sign = 0;
  double area2 = 0;
  for (int i = 0; i < 4; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % 4];
    const auto& c = p[(i + 2) % 4];
    const double cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
    if (cross == 0) return false;
    const int s = cross > 0 ? 1 : -1;
    if (sign && s != sign) return false;
    sign = s;
    area2 += a[0] * b[1] - b[0] * a[1];
  }
  return std::abs(area2) / 2 >= min_area;
}

CameraRig read_camera_table(const toml::table& t, const std::string& file, long table_line) {
  static const std::set<std::string> known = {
      "table_corners_px", "image_size_px", "fx", "fy", "cx", "cy", "dist", "robot_height_m", "object_height_m",
      "object_rgb",       "robot_polarity"};
  CameraRig c;
  c.present = true;
  long corners_line = 0, size_line = 0, fx_line = 0;
  bool have_corners = false, have_dist = false;
  int n_intrinsics = 0;
  for (auto& [k, n] : t) {
    const std::string key = "camera." + std::string(k.str());
    if (!known.count(std::string(k.str()))) input_error(file, line_of(n), key, "unknown key");
    const std::string_view name = k.str();
    if (name == "table_corners_px") {
      const auto& a = array_of(n, file, key, 4, 4, "4 corners [u, v] (SW, SE, NE, NW)");
      for (std::size_t i = 0; i < 4; ++i) {
        const auto& pt = array_of(*a.get(i), file, key, 2, 2, "a corner [u, v] in pixels");
        for (std::size_t j = 0; j < 2; ++j) c.table_corners_px[i][j] = number(*pt.get(j), file, key, -1e5, 1e5);
      }
      have_corners = true;
      corners_line = line_of(n);
    } else if (name == "image_size_px") {
      const auto& a = array_of(n, file, key, 2, 2, "[width, height] in pixels");
      c.image_width_px = int(number(*a.get(0), file, key, 16, 16384));
      c.image_height_px = int(number(*a.get(1), file, key, 16, 16384));
      size_line = line_of(n);
    } else if (name == "fx" || name == "fy") {
      (name == "fx" ? c.fx_px : c.fy_px) = number(n, file, key, 1, 1e6);
      ++n_intrinsics;
      fx_line = line_of(n);
    } else if (name == "cx" || name == "cy") {
      (name == "cx" ? c.cx_px : c.cy_px) = number(n, file, key, -1e5, 1e5);
      ++n_intrinsics;
      fx_line = line_of(n);
    } else if (name == "dist") {
      const auto& a = array_of(n, file, key, 4, 5, "4 or 5 distortion coefficients [k1, k2, p1, p2, k3]");
      for (std::size_t j = 0; j < a.size(); ++j) c.dist[j] = number(*a.get(j), file, key, -1e3, 1e3);
      have_dist = true;
    } else if (name == "robot_height_m") {
      c.robot_height_m = number(n, file, key, 0, 1);
    } else if (name == "object_height_m") {
      c.object_height_m = number(n, file, key, 0, 1);
    } else if (name == "object_rgb") {
      const auto& a = array_of(n, file, key, 3, 3, "[r, g, b], each 0..255");
      for (std::size_t j = 0; j < 3; ++j) c.object_rgb[j] = int(number(*a.get(j), file, key, 0, 255));
    } else if (name == "robot_polarity") {
      const auto s = n.value<std::string>();
      if (!s || (*s != "auto" && *s != "dark" && *s != "light"))
        input_error(file, line_of(n), key, "expected \"auto\", \"dark\" or \"light\"");
      c.robot_polarity = *s == "dark"    ? RobotPolarity::dark
                         : *s == "light" ? RobotPolarity::light
                                         : RobotPolarity::automatic;
    }
  }
  if (!have_corners)
    input_error(file, table_line, "camera.table_corners_px",
                "missing: the image positions of the table's SW, SE, NE and NW corners give the homography");
  if (!is_convex_quad(c.table_corners_px, 100.0))
    input_error(file, corners_line, "camera.table_corners_px",
                "the corners (SW, SE, NE, NW) do not form a convex quadrilateral of at least 100 px^2: "
                "check their order and values");
  if (n_intrinsics != 0 && n_intrinsics != 4)
    input_error(file, fx_line, "camera.fx", "give all of fx, fy, cx, cy (the intrinsics) or none");
  c.has_intrinsics = n_intrinsics == 4;
  if (have_dist && !c.has_intrinsics)
    input_error(file, table_line, "camera.dist", "distortion coefficients need the intrinsics fx, fy, cx, cy");
  if (c.has_intrinsics && c.image_width_px > 0 &&
      !(c.cx_px > 0 && c.cx_px < c.image_width_px && c.cy_px > 0 && c.cy_px < c.image_height_px))
    input_error(file, size_line, "camera.image_size_px",
                fmt::format("the principal point ({}, {}) lies outside the {}x{} image: the intrinsics are not "
                            "for this image size",
                            c.cx_px, c.cy_px, c.image_width_px, c.image_height_px));
  return c;
}

std::string camera_table_toml(const CameraRig& c) {
  if (!c.present) return "";
  std::string s = "\n[camera]\n";
  s += "table_corners_px = [";
  for (int i = 0; i < 4; ++i)
    s += fmt::format("{}[{}, {}]", i ? ", " : "", num(c.table_corners_px[i][0]), num(c.table_corners_px[i][1]));
  s += "]  # SW, SE, NE, NW\n";
  if (c.image_width_px > 0) s += fmt::format("image_size_px = [{}, {}]\n", c.image_width_px, c.image_height_px);
  if (c.has_intrinsics) {
    s += fmt::format("fx = {}\nfy = {}\ncx = {}\ncy = {}\n", num(c.fx_px), num(c.fy_px), num(c.cx_px), num(c.cy_px));
    s += fmt::format("dist = [{}, {}, {}, {}, {}]\n", num(c.dist[0]), num(c.dist[1]), num(c.dist[2]), num(c.dist[3]),
                     num(c.dist[4]));
  }
  s += fmt::format("robot_height_m = {}\nobject_height_m = {}\nobject_rgb = [{}, {}, {}]\nrobot_polarity = \"{}\"\n",
                   num(c.robot_height_m), num(c.object_height_m), c.object_rgb[0], c.object_rgb[1], c.object_rgb[2],
                   to_string(c.robot_polarity));
  return s;
}

}  // namespace gs
