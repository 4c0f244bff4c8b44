// SPDX-License-Identifier: MIT
#include "reports/plot/csv_export.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "core/atomic_file.h"

namespace gs::plot {

std::string csv_column_name(const Axis& axis, const char* fallback) {
  if (!axis.csv_name.empty()) return axis.csv_name;
  std::string out;
  bool sep = false;
  for (char c : axis.label) {
    auto u = static_cast<unsigned char>(c);
    bool keep = std::isalnum(u) || u >= 0x80;
    if (keep) {
      if (sep && !out.empty()) out += '_';
      out += static_cast<char>(u < 0x80 ? std::tolower(u) : u);
      sep = false;
    } else {
      sep = true;
    }
  }
  return out.empty() ? std::string(fallback) : out;
}

namespace {

struct Column {
  std::string name;
  std::vector<double> values;
};

std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += c;
  }
  return o + "\"";
}

std::string item_name(const std::string& label, const char* kind, std::size_t i) {
  return label.empty() ? fmt::format("{} {}", kind, i + 1) : label;
}

}  // namespace

std::string figure_csv(const Figure& f) {
  validate(f);
  const std::size_t n = f.panels.size();
  const bool shared_axis = f.share_x && n > 1;

  // Is there one common x vector?
  const std::vector<double>* common = nullptr;
  bool one_x = true;
  for (const Panel& p : f.panels) {
    auto see = [&](const std::vector<double>& x) {
      if (!common) common = &x;
      else if (*common != x) one_x = false;
    };
    for (const auto& s : p.lines) see(s.x);
    for (const auto& s : p.scatters) see(s.x);
    for (const auto& b : p.bands) see(b.x);
  }
  one_x = one_x && common != nullptr;

  auto x_name = [&](std::size_t pi) {
    if (shared_axis)
      for (std::size_t k = n; k-- > 0;)
        if (!f.panels[k].x.label.empty() || !f.panels[k].x.csv_name.empty()) return csv_column_name(f.panels[k].x, "x");
    return csv_column_name(f.panels[pi].x, "x");
  };

  std::vector<Column> cols;
  std::vector<std::size_t> col_panel;
  auto add = [&](std::string name, std::vector<double> v, std::size_t pi) {
    cols.push_back({std::move(name), std::move(v)});
    col_panel.push_back(pi);
  };
  if (one_x) add(x_name(n - 1), *common, n - 1);
  for (std::size_t pi = 0; pi < n; ++pi) {
    const Panel& p = f.panels[pi];
    const std::string xn = x_name(pi), yn = csv_column_name(p.y, "y");
    for (std::size_t i = 0; i < p.lines.size(); ++i) {
      std::string nm = item_name(p.lines[i].label, "line", i);
      if (!one_x) add(nm + ": " + xn, p.lines[i].x, pi);
      add(nm + ": " + yn, p.lines[i].y, pi);
    }
    for (std::size_t i = 0; i < p.scatters.size(); ++i) {
      std::string nm = item_name(p.scatters[i].label, "scatter", i);
      if (!one_x) add(nm + ": " + xn, p.scatters[i].x, pi);
      add(nm + ": " + yn, p.scatters[i].y, pi);
    }
    for (std::size_t i = 0; i < p.bands.size(); ++i) {
      std::string nm = item_name(p.bands[i].label, "band", i);
      if (!one_x) add(nm + ": " + xn, p.bands[i].x, pi);
      add(nm + ": " + yn + " lower", p.bands[i].lower, pi);
      add(nm + ": " + yn + " upper", p.bands[i].upper, pi);
    }
    for (std::size_t i = 0; i < p.ref_lines.size(); ++i) {
      const RefLine& r = p.ref_lines[i];
      const std::string& qn = r.orientation == RefLine::Orientation::horizontal ? yn : xn;
      add(item_name(r.label, "reference line", i) + ": " + qn, {r.value}, pi);
    }
    // Spans, grouped by label in order of first appearance.
    std::vector<std::string> order;
    for (const Span& s : p.spans) {
      std::string nm = s.label.empty() ? "span" : s.label;
      if (std::find(order.begin(), order.end(), nm) == order.end()) order.push_back(nm);
    }
    for (const std::string& nm : order) {
      std::vector<double> a, b;
      for (const Span& s : p.spans)
        if ((s.label.empty() ? "span" : s.label) == nm) {
          a.push_back(s.x0);
          b.push_back(s.x1);
        }
      add(nm + ": " + xn + " start", std::move(a), pi);
      add(nm + ": " + xn + " end", std::move(b), pi);
    }
  }

  // Unique names.
  std::multiset<std::string> counts;
  for (const auto& c : cols) counts.insert(c.name);
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (counts.count(cols[i].name) > 1) cols[i].name += fmt::format(" (panel {})", col_panel[i] + 1);

  std::string out;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    out += (i ? "," : "") + quote(cols[i].name);
    rows = std::max(rows, cols[i].values.size());
  }
  out += '\n';
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (i) out += ',';
      if (r < cols[i].values.size()) out += fmt::format("{}", cols[i].values[r]);
    }
    out += '\n';
  }
  return out;
}

void write_figure_csv(const Figure& figure, const std::string& path) { write_file_atomic(path, figure_csv(figure)); }

}  // namespace gs::plot
