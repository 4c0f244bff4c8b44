// SPDX-License-Identifier: MIT
#include "tests/door_trajectory.h"

#include <fmt/format.h>

#include <limits>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/run.h"

namespace gs::tests {

const std::vector<std::string>& door_trajectory_columns() {
  static const std::vector<std::string> cols = {
      "step",        "t_s",        "mode",     "object_x_m", "object_y_m",      "object_theta_rad",
      "mean_x_m",    "mean_y_m",   "var_x_m2", "var_y_m2",   "cov_xy_m2",       "goal_x_m",
      "goal_y_m",    "u_x_N",      "u_y_N",    "n_contact",  "torque_input_Nm", "torque_contact_Nm",
      "vmean_x_mps", "vmean_y_mps"};
  return cols;
}

std::string write_door_trajectory(gs::Scenario s, const std::string& work_dir) {
  s.run.duration_s = 2.0;
  s.run.log_every = 1;
  gs::RunOptions o;
  o.out_dir = work_dir;
  o.quiet = true;
  gs::run_scenario(s, o);
  CsvReader in(work_dir + "/trajectory.csv");
  std::vector<int> idx;
  std::string out;
  for (const auto& c : door_trajectory_columns()) {
    idx.push_back(in.require(c));
    out += (out.empty() ? "" : ",") + c;
  }
  out += "\n";
  while (in.next()) {
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (k) out += ",";
      out += in.cell(idx[k]);
    }
    out += "\n";
  }
  const std::string path = work_dir + "/trajectory_2s.csv";
  write_file_atomic(path, out);
  return path;
}

CsvTolerance approach_tolerance() {
  CsvTolerance t;
  t.defaults = {1e-5, 1e-6};
  for (const char* c : {"u_x_N", "u_y_N", "torque_input_Nm", "torque_contact_Nm"}) t.columns[c] = {1e-3, 1e-6};
  t.window_column = "t_s";
  t.window_max = 1.15;
  return t;
}

CsvTolerance whole_run_tolerance() {
  CsvTolerance t;
  t.defaults = {1e-5, 1e-6};  // step, t_s
  t.columns["object_x_m"] = {0.06, 0.0};
  t.columns["object_y_m"] = {0.01, 0.0};
  t.columns["object_theta_rad"] = {0.01, 0.0};
  t.columns["mean_x_m"] = {0.04, 0.0};
  t.columns["mean_y_m"] = {0.04, 0.0};
  for (const char* c : {"var_x_m2", "var_y_m2", "cov_xy_m2"}) t.columns[c] = {0.1, 0.0};
  t.columns["goal_x_m"] = {0.08, 0.0};
  t.columns["goal_y_m"] = {0.08, 0.0};
  t.skip = {"u_x_N", "u_y_N", "n_contact", "torque_input_Nm", "torque_contact_Nm", "vmean_x_mps", "vmean_y_mps"};
  return t;
}

}  // namespace gs::tests
