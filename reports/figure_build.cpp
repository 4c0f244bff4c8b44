// SPDX-License-Identifier: MIT
#include "reports/figure_build.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace gs::reports {

namespace {

const std::vector<RunTable>& tables_of(const FigureSpec& spec, const RunTables& all, const std::string& id,
                                       long line, const std::string& key) {
  auto it = all.find(id);
  if (it == all.end() || it->second.empty())
    input_error(spec.source, line, key, fmt::format("run '{}' has no results", id));
  return it->second;
}

std::vector<double> scaled(const FigureSpec& spec, const RunTable& t, const ColumnRef& c, std::size_t rows,
                           long line, const std::string& key, const std::string& run) {
  const std::vector<double>& v = t.column(c.column);
  std::vector<double> out(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    out[i] = v[i] * c.scale + c.offset;
    if (!std::isfinite(out[i]))
      input_error(spec.source, line, key,
                  fmt::format("column '{}' of run '{}' is {} at row {} (is it defined for this task?)", c.column, run,
                              std::isnan(v[i]) ? "NaN" : "infinite", i));
  }
  return out;
}

}  // namespace

plot::Figure build_figure(const FigureSpec& spec, const RunTables& all) {
  plot::Figure fig;
  fig.title = spec.title;
  fig.share_x = spec.share_x;
  fig.style.width_pt = spec.width_pt;
  fig.style.height_pt = spec.height_pt;
  for (std::size_t pi = 0; pi < spec.panels.size(); ++pi) {
    const PanelSpec& ps = spec.panels[pi];
    plot::Panel& p = fig.add_panel();
    p.title = ps.title;
    p.x.label = ps.x_label;
    p.y.label = ps.y_label;
    p.x.csv_name = ps.x_csv;
    p.y.csv_name = ps.y_csv;
    p.x.min = ps.x_min;
    p.x.max = ps.x_max;
    p.y.min = ps.y_min;
    p.y.max = ps.y_max;
    p.legend = ps.legend;
    p.grid = ps.grid;

    for (std::size_t si = 0; si < ps.spans.size(); ++si) {
      const SpanSpec& s = ps.spans[si];
      const std::string key = fmt::format("panel[{}].span[{}]", pi + 1, si + 1);
      const RunTable& t = tables_of(spec, all, s.run, s.line, key + ".run").front();
      const auto& flag = t.column(s.column);
      const auto& x = t.column(s.x);
      const std::size_t n = t.rows();
      for (std::size_t i = 0; i < n;) {
        if (flag[i] == 0) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j < n && flag[j] != 0) ++j;
        double x0 = x[i] * s.x_scale + s.x_offset;
        double x1 = x[j < n ? j : n - 1] * s.x_scale + s.x_offset;
        if (x1 < x0) std::swap(x0, x1);
        if (x1 > x0) p.add_span(x0, x1, s.label, s.color);
        i = j;
      }
    }

    for (std::size_t si = 0; si < ps.series.size(); ++si) {
      const SeriesSpec& s = ps.series[si];
      const std::string key = fmt::format("panel[{}].series[{}]", pi + 1, si + 1);
      const std::vector<RunTable>& ts = tables_of(spec, all, s.run, s.line, key + ".run");
      std::size_t rows = ts.front().rows();
      for (const RunTable& t : ts) rows = std::min(rows, t.rows());
      if (rows == 0) input_error(spec.source, s.line, key + ".run", fmt::format("run '{}' has no rows", s.run));
      std::vector<double> x = scaled(spec, ts.front(), s.x, rows, s.line, key + ".x", s.run);
      std::vector<double> y(rows, 0.0), sd(rows, 0.0);
      if (ts.size() == 1) {
        y = scaled(spec, ts.front(), s.y, rows, s.line, key + ".y", s.run);
      } else {
        std::vector<std::vector<double>> ys;
        for (const RunTable& t : ts) ys.push_back(scaled(spec, t, s.y, rows, s.line, key + ".y", s.run));
        const double n = static_cast<double>(ys.size());
        for (std::size_t i = 0; i < rows; ++i) {
          double sum = 0;
          for (const auto& v : ys) sum += v[i];
          y[i] = sum / n;
          double ss = 0;
          for (const auto& v : ys) ss += (v[i] - y[i]) * (v[i] - y[i]);
          sd[i] = std::sqrt(ss / (n - 1));
        }
      }
      if (s.band && ts.size() > 1) {
        std::vector<double> lo(rows), hi(rows);
        for (std::size_t i = 0; i < rows; ++i) {
          lo[i] = y[i] - sd[i];
          hi[i] = y[i] + sd[i];
        }
        plot::Color c = s.band_color.value_or(plot::Color{s.stroke.color.r, s.stroke.color.g, s.stroke.color.b, 0.2});
        // Bands go under every line: Panel draws bands before lines regardless of order.
        p.add_band(s.label.empty() ? "" : s.label + " ± sd", x, std::move(lo), std::move(hi), c).in_legend = false;
      }
      if (s.kind == SeriesSpec::Kind::line) {
        p.add_line(s.label, std::move(x), std::move(y), s.stroke);
      } else {
        auto& sc = p.add_scatter(s.label, std::move(x), std::move(y), s.stroke.color, s.marker);
        sc.size_pt = s.marker_size_pt;
      }
    }
    for (const RefLineSpec& l : ps.ref_lines) {
      if (l.orientation == plot::RefLine::Orientation::horizontal) p.add_hline(l.value, l.label, l.stroke);
      else p.add_vline(l.value, l.label, l.stroke);
    }
  }
  return fig;
}

}  // namespace gs::reports
