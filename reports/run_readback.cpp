// SPDX-License-Identifier: MIT
#include "reports/run_readback.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"

namespace gs::reports::detail {

Trajectory read_trajectory(const std::string& dir) {
  CsvReader csv(dir + "/trajectory.csv");
  const int t = csv.require("t_s"), mode = csv.require("mode"), x = csv.require("object_x_m"),
            th = csv.require("object_theta_rad"), nc = csv.require("n_contact"), vx = csv.require("var_x_m2"),
            vy = csv.require("var_y_m2"), tg = csv.require("target_theta_rad");
  Trajectory tr;
  while (csv.next()) {
    tr.target_theta_rad.push_back(csv.optional_number(tg).value_or(std::numeric_limits<double>::quiet_NaN()));
    tr.t_s.push_back(csv.number(t));
    tr.x_m.push_back(csv.number(x));
    tr.theta_rad.push_back(csv.number(th));
    tr.n_contact.push_back(csv.number(nc));
    tr.var_m2.push_back(csv.number(vx) + csv.number(vy));
    tr.regather.push_back(csv.cell(mode) == "regather");
  }
  if (tr.t_s.size() < 2) throw Error(fmt::format("{}/trajectory.csv: fewer than two rows", dir));
  return tr;
}

nlohmann::json read_summary(const std::string& dir) {
  const std::string path = dir + "/summary.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: {}", path, e.what()));
  }
  if (!j.is_object() || !j.contains("outcome") || !j["outcome"].is_object())
    throw Error(fmt::format("{}: no \"outcome\" object", path));
  return j;
}

double number_at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number())
    throw Error(fmt::format("{}: \"{}\" is missing or not a number", where, key));
  return j[key].get<double>();
}

bool bool_at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_boolean())
    throw Error(fmt::format("{}: \"{}\" is missing or not true/false", where, key));
  return j[key].get<bool>();
}

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

double tilt_deg(double theta_rad) { return 90.0 - deg(theta_rad); }

std::size_t row_at(const Trajectory& tr, double t_s) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < tr.t_s.size(); ++i)
    if (std::abs(tr.t_s[i] - t_s) < std::abs(tr.t_s[best] - t_s)) best = i;
  return best;
}

double turning_rate(const Trajectory& tr, double from_s, double to_s, const std::string& dir) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < tr.t_s.size(); ++i) {
    if (tr.t_s[i] < from_s || tr.t_s[i] > to_s) continue;
    const double y = tilt_deg(tr.theta_rad[i]);
    n += 1;
    st += tr.t_s[i];
    sy += y;
    stt += tr.t_s[i] * tr.t_s[i];
    sty += tr.t_s[i] * y;
  }
  const double den = n * stt - st * st;
  if (n < 2 || den <= 0)
    throw Error(fmt::format("{}/trajectory.csv: no rows between {} s and {} s", dir, from_s, to_s));
  return (n * sty - st * sy) / den;
}

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd m;
  m.n = v.size();
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(std::max<std::size_t>(1, v.size()));
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return m;
}

std::string fmt_ms(const MeanSd& m, int digits) {
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.sd, digits);
}

nlohmann::json json_ms(const MeanSd& m, const std::vector<double>& samples) {
  return {{"mean", m.mean}, {"sd", m.sd}, {"n", m.n}, {"samples", samples}};
}

}  // namespace gs::reports::detail
