// SPDX-License-Identifier: MIT
// A claim run read back from its folder (trajectory.csv, summary.json), and the statistics the
// claims and the comparison with the original simulations take of it. Internal to the reports
// module (claims.cpp, original_comparison.cpp).
//
// Why it exists: the claims are computed from the files a report wrote, never from memory, so
// that a report's folder alone reproduces its table. Every read names the file and the column or
// key when a run is missing or malformed.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gs::reports::detail {

/// The columns of trajectory.csv the claims use, one entry per row.
struct Trajectory {
  std::vector<double> t_s, x_m, theta_rad, n_contact, var_m2;  ///< var_m2 = var_x_m2 + var_y_m2
  std::vector<double> target_theta_rad;                        ///< NaN where the task has no target angle
  std::vector<bool> regather;                                  ///< the mode column is "regather"
};

/// DIR/trajectory.csv. Throws gs::Error naming the file on a missing column or bad cell, or when
/// it has fewer than two rows.
Trajectory read_trajectory(const std::string& dir);

/// DIR/summary.json. Throws gs::Error naming the file unless it parses to an object with an
/// "outcome" object.
nlohmann::json read_summary(const std::string& dir);

/// j[key] as a number / a bool; throws gs::Error "WHERE: \"KEY\" is missing or ..." otherwise.
double number_at(const nlohmann::json& j, const char* key, const std::string& where);
bool bool_at(const nlohmann::json& j, const char* key, const std::string& where);

/// Radians to degrees.
double deg(double rad);
/// The paper's angle θ (the long axis's clockwise tilt from vertical, degrees) of an object angle
/// (counter-clockwise from +x, radians).
double tilt_deg(double theta_rad);

/// Index of the row nearest in time to t_s.
std::size_t row_at(const Trajectory& tr, double t_s);

/// Least-squares slope of θ (tilt_deg, °/s) over the rows with t_s in [from_s, to_s]. Throws
/// gs::Error naming DIR/trajectory.csv when fewer than two rows lie there.
double turning_rate(const Trajectory& tr, double from_s, double to_s, const std::string& dir);

/// Mean of value(i) over the rows with t_s in [from_s, to_s]; NaN when there are none.
template <class F>
double mean_over(const Trajectory& tr, double from_s, double to_s, F value) {
  double s = 0;
  long n = 0;
  for (std::size_t i = 0; i < tr.t_s.size(); ++i)
    if (tr.t_s[i] >= from_s && tr.t_s[i] <= to_s) {
      s += value(i);
      ++n;
    }
  return n > 0 ? s / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

/// Mean and sample standard deviation (0 for fewer than two samples).
struct MeanSd {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
MeanSd mean_sd(const std::vector<double>& v);
/// "MEAN ± SD" with `digits` decimals.
std::string fmt_ms(const MeanSd& m, int digits);
/// {"mean", "sd", "n", "samples"}.
nlohmann::json json_ms(const MeanSd& m, const std::vector<double>& samples);

}  // namespace gs::reports::detail
