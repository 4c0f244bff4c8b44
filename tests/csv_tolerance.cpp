// SPDX-License-Identifier: MIT
#include "tests/csv_tolerance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"

namespace gs::tests {

CsvComparison compare_csv(const std::string& expected_path, const std::string& actual_path, const CsvTolerance& tol) {
  CsvComparison c;
  CsvReader e(expected_path), a(actual_path);
  std::ostringstream msg;
  std::vector<std::pair<int, int>> cols;  // (expected index, actual index)
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < e.header().size(); ++i) {
    const int j = a.find(e.header()[i]);
    if (j < 0) missing.push_back(e.header()[i]);
    else cols.emplace_back(static_cast<int>(i), j);
  }
  for (const auto& name : a.header())
    if (e.find(name) < 0) c.new_columns.push_back(name);
  const int window = tol.window_column.empty() ? -1 : e.require(tol.window_column);
  long text_mismatches = 0;
  std::string first_text_mismatch;
  while (true) {
    const bool more_e = e.next();
    const bool more_a = a.next();
    if (more_e != more_a) {
      msg << fmt::format("row count differs: {} has {} {} rows than {}\n", actual_path, more_e ? "fewer" : "more",
                         "data", expected_path);
      c.cells_out_of_tolerance += 1;
      break;
    }
    if (!more_e) break;
    if (window >= 0 && e.number(window) > tol.window_max) continue;
    ++c.rows_compared;
    for (const auto& [i, j] : cols) {
      const std::string& name = e.header()[static_cast<std::size_t>(i)];
      if (tol.skip.count(name)) continue;
      const auto ct = tol.columns.find(name);
      const ColumnTolerance& t = ct == tol.columns.end() ? tol.defaults : ct->second;
      const std::string_view ce = e.cell(i), ca = a.cell(j);
      double ve = 0.0, va = 0.0;
      if (parse_double(ce, ve) && parse_double(ca, va)) {
        const double bound = t.abs_tol + t.rel_tol * std::abs(ve);
        const double ratio = std::abs(va - ve) / bound;
        double& m = c.max_abs_diff[name];
        m = std::max(m, std::abs(va - ve));
        if (ratio > 1.0) ++c.cells_out_of_tolerance;
        if (ratio > c.worst_ratio || c.worst_column.empty()) {
          c.worst_ratio = ratio;
          c.worst_column = name;
          c.worst_tolerance = t;
          c.worst_line = e.line();
          c.worst_expected = ve;
          c.worst_actual = va;
        }
      } else if (ce != ca) {
        ++c.cells_out_of_tolerance;
        if (text_mismatches++ == 0)
          first_text_mismatch = fmt::format("{}:{}: column '{}': '{}', expected '{}'", expected_path, e.line(),
                                            e.header()[static_cast<std::size_t>(i)], ca, ce);
      }
    }
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    msg << fmt::format("columns of {} missing from {}: {}\n", expected_path, actual_path, list);
  }
  if (text_mismatches > 0)
    msg << fmt::format("{} non-numeric cells differ; first: {}\n", text_mismatches, first_text_mismatch);
  c.passed = missing.empty() && c.cells_out_of_tolerance == 0;
  const std::string worst =
      c.worst_column.empty()
          ? std::string("no numeric cells")
          : fmt::format(
                "worst cell {}:{} column '{}': {} vs expected {} (|diff| {:.3g} = {:.3g} x the tolerance "
                "{:g} + {:g} |expected|)",
                expected_path, c.worst_line, c.worst_column, c.worst_actual, c.worst_expected,
                std::abs(c.worst_actual - c.worst_expected), c.worst_ratio, c.worst_tolerance.abs_tol,
                c.worst_tolerance.rel_tol);
  std::string verdict =
      c.passed ? fmt::format("{} rows within tolerance; {}", c.rows_compared, worst)
               : fmt::format("{} differs from {}: {} cells out of tolerance in {} rows; {}\n{}", actual_path,
                             expected_path, c.cells_out_of_tolerance, c.rows_compared, worst, msg.str());
  if (!c.new_columns.empty()) {
    std::string list;
    for (const auto& m : c.new_columns) list += (list.empty() ? "" : ", ") + m;
    verdict += fmt::format("\n(new columns not in the baseline, not compared: {})", list);
  }
  c.message = verdict;
  return c;
}

}  // namespace gs::tests
