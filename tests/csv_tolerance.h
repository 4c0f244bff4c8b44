// SPDX-License-Identifier: MIT
// Tolerant comparison of two CSV files (a trajectory and its stored baseline).
//
// Why it exists: bit-exact state hashes (golden_state.h) hold only for one binary and libm; a
// trajectory compared with tolerances survives 1-ulp differences of sin/cos/atan2 between
// machines and still catches every change a person would call a change. A numeric cell passes
// when |actual - expected| <= abs_tol + rel_tol * |expected|; other cells (mode names, empty
// cells) must be equal. Tolerances may differ by column, columns may be skipped, and the rows
// compared may be limited to a window (e.g. t_s <= 1.15). Columns are matched by name: a baseline column missing from
// the actual file fails, a new column in the actual file is reported but not compared.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace gs::tests {

struct ColumnTolerance {
  double abs_tol = 1e-6;  ///< in the column's unit
  double rel_tol = 1e-6;  ///< of |expected|
};

struct CsvTolerance {
  ColumnTolerance defaults;
  std::map<std::string, ColumnTolerance> columns;  ///< per-column overrides
  std::set<std::string> skip;                      ///< columns not compared
  /// Only rows whose expected `window_column` value is <= window_max are compared (empty: all).
  std::string window_column;
  double window_max = 0.0;
};

struct CsvComparison {
  bool passed = false;
  long rows_compared = 0;
  long cells_out_of_tolerance = 0;
  /// The worst numeric cell: largest |a - e| / (abs_tol + rel_tol |e|) (> 1 means out of tolerance).
  /// Also the largest |a - e| of every compared numeric column (for choosing tolerances).
  std::map<std::string, double> max_abs_diff;
  std::string worst_column;
  long worst_line = 0;  ///< 1-based line in the expected file
  double worst_expected = 0.0, worst_actual = 0.0, worst_ratio = 0.0;
  ColumnTolerance worst_tolerance;
  std::vector<std::string> new_columns;  ///< in the actual file only
  std::string message;                   ///< verdict and the worst cell (always filled)
};

/// Compares the files. Throws gs::Error (naming file and line) when either cannot be read.
CsvComparison compare_csv(const std::string& expected_path, const std::string& actual_path,
                          const CsvTolerance& tolerance);

}  // namespace gs::tests
