// SPDX-License-Identifier: MIT
#include "reports/run_table.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "core/controllers/task.h"
#include "core/csv.h"
#include "core/error.h"

namespace gs::reports {

namespace {
const char* const kRaw[] = {"step",
                            "t_s",
                            "mode",
                            "object_x_m",
                            "object_y_m",
                            "object_theta_rad",
                            "mean_x_m",
                            "mean_y_m",
                            "var_x_m2",
                            "var_y_m2",
                            "cov_xy_m2",
                            "goal_x_m",
                            "goal_y_m",
                            "u_x_N",
                            "u_y_N",
                            "n_contact",
                            "torque_input_Nm",
                            "torque_contact_Nm",
                            "target_theta_rad",
                            "line_a",
                            "line_b",
                            "line_c",
                            "vmean_x_mps",
                            "vmean_y_mps",
                            "light_mask"};
// Columns a trajectory.csv may lack: light_mask came after the others (older files, and
// in-memory tables from rows that do not carry it, get NaN).
constexpr const char* kOptionalRaw = "light_mask";
const char* const kDerived[] = {"object_theta_deg", "target_theta_deg", "tilt_deg",  "target_tilt_deg",
                                "tilt_error_deg",   "line_px_m",        "line_py_m", "regather"};
// Mode::regather in core/controllers/task.h (mean = 0, push = 1, regather = 2).
constexpr double kRegatherMode = 2;
}  // namespace

const std::vector<std::string>& run_table_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v(std::begin(kRaw), std::end(kRaw));
    v.insert(v.end(), std::begin(kDerived), std::end(kDerived));
    return v;
  }();
  return names;
}

bool RunTable::has(const std::string& name) const { return std::find(names.begin(), names.end(), name) != names.end(); }

const std::vector<double>& RunTable::column(const std::string& name) const {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw Error(fmt::format("run table has no column '{}'", name));
  return columns[static_cast<std::size_t>(it - names.begin())];
}

void RunTable::add(std::string name, std::vector<double> values) {
  if (!columns.empty() && values.size() != rows())
    throw Error(fmt::format("run table: column '{}' has {} rows, the table {}", name, values.size(), rows()));
  if (has(name)) throw Error(fmt::format("run table: column '{}' added twice", name));
  names.push_back(std::move(name));
  columns.push_back(std::move(values));
}

RunTable read_run_table(const std::string& path) {
  CsvReader csv(path);
  std::vector<int> index;
  for (const char* name : kRaw) index.push_back(std::string(name) == kOptionalRaw ? csv.find(name) : csv.require(name));
  const std::size_t n_raw = std::size(kRaw);
  std::vector<std::vector<double>> cols(n_raw);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (csv.next()) {
    for (std::size_t k = 0; k < n_raw; ++k) {
      const int c = index[k];
      double v = nan;
      if (c < 0) {
        // optional column absent
      } else if (std::string_view(kRaw[k]) == "mode") {
        Mode m;
        if (!parse_mode(csv.cell(c), m))
          input_error(path, csv.line(), "mode", fmt::format("unknown mode '{}'", csv.cell(c)));
        v = static_cast<double>(static_cast<int>(m));
      } else {
        v = csv.optional_number(c).value_or(nan);  // empty cells: no value (no line, force mode)
      }
      cols[k].push_back(v);
    }
  }
  RunTable t;
  for (std::size_t k = 0; k < n_raw; ++k) t.add(kRaw[k], std::move(cols[k]));
  add_derived_columns(t);
  return t;
}

void add_derived_columns(RunTable& t) {
  if (!t.has(kOptionalRaw))
    t.add(kOptionalRaw, std::vector<double>(t.rows(), std::numeric_limits<double>::quiet_NaN()));
  const auto& th = t.column("object_theta_rad");
  const auto& tg = t.column("target_theta_rad");
  const auto& ox = t.column("object_x_m");
  const auto& oy = t.column("object_y_m");
  const auto& a = t.column("line_a");
  const auto& b = t.column("line_b");
  const auto& c = t.column("line_c");
  const auto& mode = t.column("mode");
  const std::size_t n = t.rows();
  const double deg = 180 / std::numbers::pi;
  std::vector<double> th_deg(n), tg_deg(n), tilt(n), ttilt(n), err(n), px(n), py(n), reg(n);
  for (std::size_t i = 0; i < n; ++i) {
    th_deg[i] = th[i] * deg;
    tg_deg[i] = tg[i] * deg;
    tilt[i] = 90 - th_deg[i];
    ttilt[i] = 90 - tg_deg[i];
    double e = std::remainder(tilt[i] - ttilt[i], 360.0);
    err[i] = e == -180 ? 180 : e;
    const double n2 = a[i] * a[i] + b[i] * b[i];
    if (n2 > 0) {
      const double d = (a[i] * ox[i] + b[i] * oy[i] + c[i]) / n2;
      px[i] = ox[i] - d * a[i];
      py[i] = oy[i] - d * b[i];
    } else {
      px[i] = py[i] = std::numeric_limits<double>::quiet_NaN();
    }
    reg[i] = mode[i] == kRegatherMode ? 1 : 0;
  }
  t.add("object_theta_deg", std::move(th_deg));
  t.add("target_theta_deg", std::move(tg_deg));
  t.add("tilt_deg", std::move(tilt));
  t.add("target_tilt_deg", std::move(ttilt));
  t.add("tilt_error_deg", std::move(err));
  t.add("line_px_m", std::move(px));
  t.add("line_py_m", std::move(py));
  t.add("regather", std::move(reg));
}

}  // namespace gs::reports
