// SPDX-License-Identifier: MIT
#include "core/sweep/results.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/csv.h"
#include "core/error.h"
#include "core/run.h"

namespace gs::sweep {

std::string csv_cell(const std::string& s) {
  bool quote = !s.empty() && (s.front() == ' ' || s.back() == ' ');
  for (char c : s) quote = quote || c == ',' || c == '"' || c == '\n' || c == '\r';
  if (!quote) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += c;
  }
  return o + "\"";
}

std::string csv_number(double x) { return std::isnan(x) ? std::string() : fmt::format("{}", x); }

std::string runs_header(const SweepDef& d) {
  std::string h = "run";
  for (const auto& p : d.parameters) h += "," + csv_cell(p.key);
  h += ",seed,status,error";
  for (const auto& o : d.outputs) h += "," + csv_cell(o.path);
  return h;
}

std::string format_row(const SweepDef& d, const RunSpec& spec, const std::vector<double>& values,
                       const std::string& error) {
  std::string r = std::to_string(spec.index);
  for (const auto& v : spec.values) r += "," + csv_cell(v.csv());
  std::string e = error;
  for (char& c : e)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  r += fmt::format(",{},{},{}", spec.seed, error.empty() ? "ok" : "error", csv_cell(e));
  for (std::size_t k = 0; k < d.outputs.size(); ++k) r += "," + (error.empty() ? csv_number(values[k]) : "");
  return r;
}

double summary_value(const nlohmann::json& summary, const std::string& path, std::string* why) {
  const nlohmann::json* j = &summary;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    std::size_t dot = path.find('.', pos);
    if (dot == std::string::npos) dot = path.size();
    const std::string part = path.substr(pos, dot - pos);
    if (j->is_object()) {
      auto it = j->find(part);
      if (it == j->end()) {
        if (why) *why = fmt::format("summary.json has no '{}'", path.substr(0, dot));
        return NAN;
      }
      j = &*it;
    } else if (j->is_array()) {
      std::int64_t i = -1;
      if (!parse_int(part, i) || i < 0 || std::size_t(i) >= j->size()) {
        if (why)
          *why = fmt::format("'{}' is an array of {}; '{}' is not an index in it", path.substr(0, pos ? pos - 1 : 0),
                             j->size(), part);
        return NAN;
      }
      j = &(*j)[std::size_t(i)];
    } else {
      if (why) *why = fmt::format("'{}' is a value, it has no '{}'", path.substr(0, pos ? pos - 1 : 0), part);
      return NAN;
    }
    pos = dot + 1;
  }
  if (j->is_number()) return j->get<double>();
  if (j->is_boolean()) return j->get<bool>() ? 1.0 : 0.0;
  if (j->is_null()) return NAN;
  if (why) *why = fmt::format("'{}' is {}, not a number", path, j->is_string() ? "a string" : "a table or array");
  return NAN;
}

namespace {

void leaves(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      leaves(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) leaves(j[i], prefix + "." + std::to_string(i), out);
  } else if (j.is_number() || j.is_boolean() || j.is_null()) {
    out.push_back(prefix);
  }
}

std::vector<std::string> split_csv(const std::string& row) {
  std::vector<std::string> cells(1);
  bool q = false;
  for (std::size_t i = 0; i < row.size(); ++i) {
    char c = row[i];
    if (q) {
      if (c == '"' && i + 1 < row.size() && row[i + 1] == '"') cells.back() += '"', ++i;
      else if (c == '"') q = false;
      else cells.back() += c;
    } else if (c == '"') {
      q = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace

void check_outputs(const SweepDef& d, const nlohmann::json& summary) {
  for (std::size_t k = 0; k < d.outputs.size(); ++k) {
    std::string why;
    double v = summary_value(summary, d.outputs[k].path, &why);
    if (std::isnan(v) && !why.empty()) {
      std::vector<std::string> have;
      leaves(summary, "", have);
      std::string list;
      for (const auto& h : have)
        if (h != "wall_s" && h != "real_time_factor") list += (list.empty() ? "" : ", ") + h;
      input_error(d.source, d.outputs[k].line, fmt::format("outputs.summary[{}]", k),
                  fmt::format("{} (numeric values of this scenario's summary.json: {})", why, list));
    }
  }
}

std::string run_row(const SweepDef& d, const std::string& base_toml, const RunSpec& spec, const std::string& out_dir,
                    double* wall_s) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> values(d.outputs.size(), NAN);
  std::string error;
  try {
    Scenario s = run_scenario_of(base_toml, spec);
    RunOptions o;
    o.quiet = true;
    if (d.trajectory) o.out_dir = fmt::format("{}/runs/{:06}", out_dir, spec.index);
    RunResult r = run_scenario(s, o);
    for (std::size_t k = 0; k < d.outputs.size(); ++k) values[k] = summary_value(r.summary, d.outputs[k].path);
  } catch (const std::exception& e) {
    error = e.what();
    if (error.empty()) error = "unknown error";
  }
  if (wall_s) *wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return format_row(d, spec, values, error);
}

RunRow parse_row(const SweepDef& d, const std::string& row) {
  auto cells = split_csv(row);
  const std::size_t np = d.parameters.size(), no = d.outputs.size();
  if (cells.size() != 4 + np + no)
    throw Error(fmt::format("sweep: a result row has {} cells, expected {}: '{}'", cells.size(), 4 + np + no, row));
  RunRow r;
  std::int64_t i = 0;
  if (!parse_int(cells[0], i) || i < 0) throw Error(fmt::format("sweep: bad run index in '{}'", row));
  r.index = std::size_t(i);
  r.point = r.index / d.seeds_per_point();
  std::int64_t seed = 0;
  if (!parse_int(cells[1 + np], seed)) throw Error(fmt::format("sweep: bad seed in '{}'", row));
  r.seed = std::uint64_t(seed);
  r.ok = cells[2 + np] == "ok";
  r.error = cells[3 + np];
  r.values.assign(no, NAN);
  for (std::size_t k = 0; k < no; ++k) {
    const std::string& c = cells[4 + np + k];
    if (c.empty()) continue;
    double x;
    if (!parse_double(c, x)) throw Error(fmt::format("sweep: bad value '{}' in '{}'", c, row));
    r.values[k] = x;
  }
  return r;
}

double quantile_sorted(const std::vector<double>& v, double p) {
  if (v.empty()) return NAN;
  const double h = (double(v.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - double(lo)) * (v[hi] - v[lo]);
}

Stats summarize(std::vector<double> values, const std::vector<double>& ps) {
  std::erase_if(values, [](double x) { return !std::isfinite(x); });
  std::sort(values.begin(), values.end());
  Stats s;
  s.n = long(values.size());
  if (s.n > 0) {
    double sum = 0;
    for (double x : values) sum += x;
    s.mean = sum / double(s.n);
  }
  if (s.n > 1) {
    double ss = 0;
    for (double x : values) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / double(s.n - 1));
  }
  for (double p : ps) s.quantiles.push_back(quantile_sorted(values, p));
  return s;
}

SweepResults aggregate(const SweepDef& d, std::vector<RunRow> rows, const std::string& out_dir) {
  SweepResults r;
  r.def = &d;
  r.out_dir = out_dir;
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  r.runs = std::move(rows);
  std::size_t i = 0;
  while (i < r.runs.size()) {
    std::size_t j = i;
    while (j < r.runs.size() && r.runs[j].point == r.runs[i].point) ++j;
    PointStats p;
    p.point = r.runs[i].point;
    p.values = point_values(d, p.point);
    p.runs = long(j - i);
    for (std::size_t k = i; k < j; ++k) p.failed += r.runs[k].ok ? 0 : 1;
    for (std::size_t o = 0; o < d.outputs.size(); ++o) {
      std::vector<double> v;
      for (std::size_t k = i; k < j; ++k)
        if (r.runs[k].ok) v.push_back(r.runs[k].values[o]);
      p.outputs.push_back(summarize(std::move(v), d.quantiles));
    }
    r.points.push_back(std::move(p));
    i = j;
  }
  return r;
}

std::string quantile_name(double p) { return fmt::format("q{}", std::stod(fmt::format("{:.10g}", p * 100))); }

std::string aggregate_csv(const SweepResults& r) {
  const SweepDef& d = *r.def;
  std::string t = "point";
  for (const auto& p : d.parameters) t += "," + csv_cell(p.key);
  t += ",runs,failed";
  for (const auto& o : d.outputs) {
    t += fmt::format(",{0}.n,{0}.mean,{0}.sd", o.path);
    for (double q : d.quantiles) t += fmt::format(",{}.{}", o.path, quantile_name(q));
  }
  t += "\n";
  for (const auto& p : r.points) {
    t += std::to_string(p.point);
    for (const auto& v : p.values) t += "," + csv_cell(v.csv());
    t += fmt::format(",{},{}", p.runs, p.failed);
    for (const auto& s : p.outputs) {
      t += fmt::format(",{},{},{}", s.n, csv_number(s.mean), csv_number(s.sd));
      for (double q : s.quantiles) t += "," + csv_number(q);
    }
    t += "\n";
  }
  return t;
}

namespace {
std::vector<ResultWriter>& writers() {
  static std::vector<ResultWriter> w;
  return w;
}
}  // namespace

void register_result_writer(const ResultWriter& w) { writers().push_back(w); }
const std::vector<ResultWriter>& result_writers() { return writers(); }

}  // namespace gs::sweep
