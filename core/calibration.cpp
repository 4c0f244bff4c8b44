// SPDX-License-Identifier: MIT
#include "core/calibration.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "core/toml_parse.h"
#include "core/toml_text.h"

namespace gs {
namespace {

void write_value(std::string& out, const char* key, const CalibratedValue& v, const char* unit) {
  if (v.value) out += fmt::format("{} = {}  # {}\n", key, toml_double(*v.value), unit);
  if (v.sd) out += fmt::format("{}_sd = {}  # standard deviation, {}\n", key, toml_double(*v.sd), unit);
  out += fmt::format("{}_status = {}\n", key, toml_string(v.status));
}

}  // namespace

std::string to_toml(const Calibration& c) {
  std::string o = "# globalswarm calibration (globalswarm fit); load with `globalswarm run --calibration FILE`.\n";
  o += fmt::format("# recording: {}\n\n[robot]\n", c.recording);
  write_value(o, "speed_mps", c.speed_mps, "m/s, terminal speed toward the lights");
  write_value(o, "response_time_s", c.response_time_s, "s, first-order time constant");
  if (c.has_object) {
    o += "\n[object]\n";
    write_value(o, "ground_friction", c.ground_friction, "Coulomb coefficient of the object on the table");
  }
  o += "\n[fit]\n";
  o += fmt::format("residual_rms_m = {}  # stage 1 free-motion position residual RMS\n", toml_double(c.residual_rms_m));
  o += fmt::format("samples = {}  # stage 1 position samples used\n", c.samples);
  o += fmt::format("segments = {}  # stage 1 free-motion segments\n", c.segments);
  o += fmt::format("time_span_s = {}  # of the recorded robot data\n", toml_double(c.time_span_s));
  if (c.has_object) {
    o += fmt::format("object_residual_rms_m = {}  # stage 2 object position residual RMS\n",
                     toml_double(c.object_residual_rms_m));
    o += fmt::format("object_samples = {}\n", c.object_samples);
  }
  return o;
}

Calibration read_calibration(const std::string& path) {
  const toml::table doc = parse_toml_text(read_text_file(path), path);
  Calibration c;
  auto line = [](const toml::node& n) { return long(n.source().begin.line); };
  auto number = [&](const toml::node& n, const std::string& key) {
    double v;
    if (auto f = n.as_floating_point()) v = f->get();
    else if (auto i = n.as_integer()) v = double(i->get());
    else input_error(path, line(n), key, "expected a number");
    if (!std::isfinite(v)) input_error(path, line(n), key, "must be finite");
    return v;
  };
  // A count: a whole number 0..1e15 (a double outside long's range would be undefined).
  auto count = [&](const toml::node& n, const std::string& key) {
    const double v = number(n, key);
    if (v < 0 || v > 1e15 || v != std::floor(v))
      input_error(path, line(n), key, fmt::format("{} is not a count (a whole number 0..1e15)", v));
    return long(v);
  };
  auto read_value = [&](const toml::table& t, const std::string& sec, const std::string& key, CalibratedValue& v,
                        double lo, double hi) {
    if (auto* n = t.get(key)) {
      v.value = number(*n, sec + "." + key);
      if (*v.value < lo || *v.value > hi)
        input_error(path, line(*n), sec + "." + key, fmt::format("{} is out of range [{}, {}]", *v.value, lo, hi));
    }
    if (auto* n = t.get(key + "_sd")) {
      v.sd = number(*n, sec + "." + key + "_sd");
      if (*v.sd < 0) input_error(path, line(*n), sec + "." + key + "_sd", "a standard deviation cannot be negative");
    }
    if (auto* n = t.get(key + "_status")) {
      if (!n->as_string()) input_error(path, line(*n), sec + "." + key + "_status", "expected a string");
      v.status = n->as_string()->get();
    } else {
      v.status = v.value ? "fitted" : "not fitted";
    }
  };
  const std::set<std::string> known = {"robot", "object", "fit"};
  for (auto& [k, n] : doc)
    if (!known.count(std::string(k.str())) || !n.as_table())
      input_error(path, line(n), std::string(k.str()), "unknown section (expected [robot], [object], [fit])");
  if (auto* t = doc["robot"].as_table()) {
    for (auto& [k, n] : *t) {
      std::string key(k.str());
      if (key.rfind("speed_mps", 0) != 0 && key.rfind("response_time_s", 0) != 0)
        input_error(path, line(n), "robot." + key, "unknown key");
    }
    read_value(*t, "robot", "speed_mps", c.speed_mps, 1e-6, 100.0);
    read_value(*t, "robot", "response_time_s", c.response_time_s, 1e-3, 1e4);
  }
  if (auto* t = doc["object"].as_table()) {
    c.has_object = true;
    for (auto& [k, n] : *t)
      if (std::string(k.str()).rfind("ground_friction", 0) != 0)
        input_error(path, line(n), "object." + std::string(k.str()), "unknown key");
    read_value(*t, "object", "ground_friction", c.ground_friction, 0.0, 100.0);
  }
  if (auto* t = doc["fit"].as_table()) {
    if (auto* n = t->get("residual_rms_m")) c.residual_rms_m = number(*n, "fit.residual_rms_m");
    if (auto* n = t->get("samples")) c.samples = count(*n, "fit.samples");
    if (auto* n = t->get("segments")) c.segments = count(*n, "fit.segments");
    if (auto* n = t->get("time_span_s")) c.time_span_s = number(*n, "fit.time_span_s");
    if (auto* n = t->get("object_residual_rms_m")) c.object_residual_rms_m = number(*n, "fit.object_residual_rms_m");
    if (auto* n = t->get("object_samples")) c.object_samples = count(*n, "fit.object_samples");
  }
  if (!c.speed_mps.value && !c.response_time_s.value && !c.ground_friction.value)
    throw Error(
        fmt::format("{}: no identified value to apply ([robot] speed_mps, response_time_s, [object] "
                    "ground_friction)",
                    path));
  return c;
}

std::string apply_calibration(const Calibration& c, const std::string& path, Scenario& s) {
  std::string log;
  if (c.speed_mps.value) {
    s.kilobot.speed_mps = *c.speed_mps.value;
    log += fmt::format("kilobot.speed_mps = {}\n", *c.speed_mps.value);
  }
  if (c.response_time_s.value) {
    s.kilobot.response_time_s = *c.response_time_s.value;
    log += fmt::format("kilobot.response_time_s = {}\n", *c.response_time_s.value);
  }
  if (c.ground_friction.value) {
    s.physics.object_ground_friction = *c.ground_friction.value;
    log += fmt::format("physics.object_ground_friction = {}\n", *c.ground_friction.value);
  }
  s.calibration_file = path;
  return log;
}

}  // namespace gs
