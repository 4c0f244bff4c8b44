// SPDX-License-Identifier: MIT
// RunTable: one simulation run as named numeric columns, the input of figure definitions.
//
// Why it exists: figure definitions (figure_def.h) refer to quantities by name ("t_s",
// "tilt_deg"). The table holds the columns of trajectory.csv (core/run.h, kTrajectoryColumns,
// light_mask last: the lights applied in lights mode, NaN in force mode) plus derived ones the
// paper plots:
//   object_theta_deg, target_theta_deg  the major-axis angle from +x and its target, in degrees
//   tilt_deg, target_tilt_deg           the paper's θ: clockwise tilt of the major axis from
//                                       vertical, 90° − object_theta_deg (Figs. 2-5 and 8 plot
//                                       this; the door's angle of Fig. 2)
//   tilt_error_deg                      tilt_deg − target_tilt_deg, wrapped to (−180, 180] (Fig. 4's Δθ)
//   line_px_m, line_py_m                the point of the task's line nearest to the object (eq. 8);
//                                       NaN when the run has no line
//   regather                            1 while the swarm is in variance control, else 0
#pragma once

#include <string>
#include <vector>

namespace gs::reports {

struct RunTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< all of rows() values

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  /// The column, or throws gs::Error "run table has no column 'NAME'".
  const std::vector<double>& column(const std::string& name) const;
  bool has(const std::string& name) const;
  void add(std::string name, std::vector<double> values);
};

/// Every column name a RunTable from a simulation run has (raw trajectory columns first).
const std::vector<std::string>& run_table_columns();

/// Adds the derived columns listed above to a table holding the raw trajectory columns. A table
/// without `light_mask` (the last raw column, added to trajectory.csv after the others) first
/// gets one of NaN.
void add_derived_columns(RunTable& table);

/// Reads a run's trajectory.csv back into a table: the raw columns (mode as its numeric value,
/// empty cells as NaN; `light_mask` may be absent, as in files written before it existed) plus
/// the derived ones. Throws gs::Error "FILE:LINE: ..." for a missing column, a bad cell or an
/// unknown mode.
RunTable read_run_table(const std::string& trajectory_csv);

}  // namespace gs::reports
