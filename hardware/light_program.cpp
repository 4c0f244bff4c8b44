// SPDX-License-Identifier: MIT
#include "hardware/light_program.h"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "hardware/light_mask.h"

namespace gs::hardware {

double LightProgram::period_s() const {
  double p = 0;
  for (const auto& s : steps) p += s.duration_s;
  return p;
}

double LightProgram::length_s() const {
  return repeat > 0 ? double(repeat) * period_s() : std::numeric_limits<double>::infinity();
}

unsigned LightProgram::mask_at(double t_s) const {
  const double period = period_s();
  if (steps.empty() || !(period > 0)) return 0u;
  const double t = std::max(0.0, t_s) + 1e-6;
  if (t >= length_s()) return 0u;
  double in = std::fmod(t, period);
  for (const auto& s : steps) {
    if (in < s.duration_s) return s.mask;
    in -= s.duration_s;
  }
  return steps.back().mask;
}

namespace {

// The LIGHTS part of a step: names joined by '+', "off", or a mask value.
unsigned parse_step_lights(const std::string& lights) {
  if (lights == "off" || lights == "OFF") return 0u;
  if (std::isdigit(static_cast<unsigned char>(lights[0]))) return parse_mask_value(lights);
  std::string list = lights;
  for (char& c : list)
    if (c == '+') c = ',';
  if (list.find(",,") != std::string::npos || list.front() == ',' || list.back() == ',')
    throw Error("an empty light name in '" + lights + "'");
  return parse_light_names(list);
}

}  // namespace

LightProgram parse_light_program(const std::string& text, int repeat) {
  if (repeat < 0) throw Error(fmt::format("--repeat: {} is not a count (>= 0; 0 = until the run ends)", repeat));
  LightProgram p;
  p.repeat = repeat;
  std::istringstream in(text);
  std::string step;
  int n = 0;
  while (in >> step) {
    ++n;
    const auto where = fmt::format("--program: step {} '{}'", n, step);
    const auto colon = step.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == step.size())
      throw Error(where + ": expected LIGHTS:SECONDS, e.g. E:10, N+NE:5 or 0x05:5");
    ProgramStep s;
    try {
      s.mask = parse_step_lights(step.substr(0, colon));
    } catch (const Error& e) {
      throw Error(where + ": lights: " + e.what());
    }
    const std::string secs = step.substr(colon + 1);
    char* end = nullptr;
    s.duration_s = std::strtod(secs.c_str(), &end);
    if (end == secs.c_str() || *end != '\0' || !std::isfinite(s.duration_s) || !(s.duration_s > 0))
      throw Error(where + ": seconds: '" + secs + "' is not a positive number of seconds");
    p.steps.push_back(s);
  }
  if (p.steps.empty()) throw Error("--program: no steps (expected e.g. \"E:10 N:5 W:5 S:5\")");
  return p;
}

LightProgram scenario_light_program(const KilobotDef& kb) {
  LightProgram p;
  for (double m : kb.program_masks) p.steps.push_back({unsigned(m), kb.program_period_s});
  return p;
}

}  // namespace gs::hardware
