// SPDX-License-Identifier: MIT
// A sweep's results: the rows of runs.csv, the statistics of aggregate.csv, and the hook
// through which modules above core write more (the plots of reports/).
//
// Why the hook: the plots need cairo (reports/plot), and core must not depend on reports. A
// module registers a ResultWriter from a static initializer in its gs_<module>_cli OBJECT
// library; `globalswarm sweep` calls every registered writer after aggregate.csv.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sweep/sweep_def.h"

namespace gs::sweep {

/// The runs.csv header: run,<parameter keys>,seed,status,error,<output paths>.
std::string runs_header(const SweepDef& def);

/// Executes one run in memory (or into DIR/runs/NNNNNN/ when def.trajectory) and returns its
/// runs.csv row. Never throws: a failed run gives status "error" and the message.
std::string run_row(const SweepDef& def, const std::string& base_toml, const RunSpec& spec, const std::string& out_dir,
                    double* wall_s = nullptr);

/// The row of a run given its outcome (`error` empty = ok).
std::string format_row(const SweepDef& def, const RunSpec& spec, const std::vector<double>& values,
                       const std::string& error);

/// The value at a dotted path of a summary ("outcome.targets.0.reached_s"): numbers as they
/// are, booleans as 0/1, null as NaN. Sets `why` and returns NaN when there is no such number.
double summary_value(const nlohmann::json& summary, const std::string& path, std::string* why = nullptr);

/// Checks every output path against a summary; throws gs::input_error (sweep file, line, key)
/// naming the paths the summary does have.
void check_outputs(const SweepDef& def, const nlohmann::json& summary);

/// One parsed row of runs.csv.
struct RunRow {
  std::size_t index = 0, point = 0;
  std::uint64_t seed = 0;
  bool ok = false;
  std::string error;
  std::vector<double> values;  ///< one per output; NaN = no value
};
/// Parses a row written by format_row (quoted cells allowed). Throws gs::Error.
RunRow parse_row(const SweepDef& def, const std::string& row);

struct Stats {
  long n = 0;                     ///< finite values
  double mean = NAN, sd = NAN;    ///< sd: sample standard deviation (n - 1); NaN for n < 2
  std::vector<double> quantiles;  ///< linear interpolation between order statistics (R type 7)
};
Stats summarize(std::vector<double> values, const std::vector<double>& probabilities);
/// The p-quantile of sorted values (R type 7); NaN if empty.
double quantile_sorted(const std::vector<double>& sorted, double p);

struct PointStats {
  std::size_t point = 0;
  std::vector<Value> values;  ///< parameter values
  long runs = 0, failed = 0;
  std::vector<Stats> outputs;  ///< one per output, over the point's successful runs
};

struct SweepResults {
  const SweepDef* def = nullptr;
  std::string out_dir;
  std::vector<RunRow> runs;        ///< sorted by index; only the runs done so far
  std::vector<PointStats> points;  ///< every point with at least one run
};

/// Per-point statistics of the rows.
SweepResults aggregate(const SweepDef& def, std::vector<RunRow> rows, const std::string& out_dir);

/// The aggregate.csv text: point,<keys>,runs,failed, then per output <path>.n, .mean, .sd,
/// .q<percent> (q5, q50, q95 for the default quantiles).
std::string aggregate_csv(const SweepResults& r);

/// Column suffix of a quantile: 0.05 -> "q5", 0.025 -> "q2.5".
std::string quantile_name(double p);

/// A CSV cell, quoted (RFC 4180) when it holds a comma, a quote or leading/trailing space.
std::string csv_cell(const std::string& s);
/// Shortest round-trip text of a number; empty for NaN.
std::string csv_number(double x);

struct ResultWriter {
  const char* name = "";
  /// Writes files into r.out_dir; returns their paths. Throws gs::Error on failure.
  std::vector<std::string> (*write)(const SweepResults& r) = nullptr;
};
void register_result_writer(const ResultWriter& w);
const std::vector<ResultWriter>& result_writers();

struct ResultWriterRegistrar {
  explicit ResultWriterRegistrar(const ResultWriter& w) { register_result_writer(w); }
};

}  // namespace gs::sweep
