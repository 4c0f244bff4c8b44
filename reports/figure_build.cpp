// SPDX-License-Identifier: MIT
#include "reports/figure_build.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace gs::reports {

namespace {

const std::vector<RunTable>& tables_of(const FigureSpec& spec, const RunTables& all, const std::string& id, long line,
                                       const std::string& key) {
  auto it = all.find(id);
  if (it == all.end() || it->second.empty())
    input_error(spec.source, line, key, fmt::format("run '{}' has no results", id));
  return it->second;
}

std::vector<double> scaled(const FigureSpec& spec, const RunTable& t, const ColumnRef& c, std::size_t rows, long line,
                           const std::string& key, const std::string& run) {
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

// The statistic of one run over the series' time window.
double sweep_stat(const FigureSpec& spec, const SeriesSpec& s, const RunTable& t, const std::string& key,
                  const std::string& run) {
  const std::vector<double> y = scaled(spec, t, s.y, t.rows(), s.line, key + ".y", run);
  const std::vector<double>& ts = t.column("t_s");
  double n = 0, sum = 0, st = 0, stt = 0, sty = 0, lo = INFINITY, hi = -INFINITY, last = NAN;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (ts[i] < s.from_s || ts[i] > s.to_s) continue;
    if (s.stat == SweepStat::time_to && y[i] >= s.threshold) return ts[i];
    n += 1;
    sum += y[i];
    st += ts[i];
    stt += ts[i] * ts[i];
    sty += ts[i] * y[i];
    lo = std::min(lo, y[i]);
    hi = std::max(hi, y[i]);
    last = y[i];
  }
  if (s.stat == SweepStat::time_to)
    input_error(
        spec.source, s.line, key + ".threshold",
        fmt::format("run '{}' never reaches {} in the window (a longer run or a lower threshold?)", run, s.threshold));
  if (n == 0) input_error(spec.source, s.line, key + ".from_s", fmt::format("run '{}' has no rows in the window", run));
  switch (s.stat) {
    case SweepStat::final:
      return last;
    case SweepStat::mean:
      return sum / n;
    case SweepStat::max:
      return hi;
    case SweepStat::min:
      return lo;
    case SweepStat::slope: {
      const double den = n * stt - st * st;
      if (n < 2 || den <= 0)
        input_error(spec.source, s.line, key + ".stat", fmt::format("run '{}': a slope needs two times", run));
      return (n * sty - st * sum) / den;
    }
    case SweepStat::time_to:
      break;
  }
  return NAN;
}

void add_sweep_series(const FigureSpec& spec, const SeriesSpec& s, const RunTables& all, const std::string& key,
                      plot::Panel& p) {
  const SweepSpec& w = *spec.find_sweep(s.sweep);
  std::vector<double> x, y, lo, hi;
  bool several = false;
  for (std::size_t k = 0; k < w.values.size(); ++k) {
    const std::vector<RunTable>& ts = tables_of(spec, all, w.run_ids[k], s.line, key + ".sweep");
    std::vector<double> v;
    for (const RunTable& t : ts) v.push_back(sweep_stat(spec, s, t, key, w.run_ids[k]));
    double mean = 0;
    for (double d : v) mean += d;
    mean /= static_cast<double>(v.size());
    double ss = 0;
    for (double d : v) ss += (d - mean) * (d - mean);
    const double sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0;
    several = several || v.size() > 1;
    x.push_back(w.values[k] * s.x.scale + s.x.offset);
    y.push_back(mean);
    lo.push_back(mean - sd);
    hi.push_back(mean + sd);
  }
  if (s.band && several) {
    plot::Color c = s.band_color.value_or(plot::Color{s.stroke.color.r, s.stroke.color.g, s.stroke.color.b, 0.2});
    p.add_band(s.label.empty() ? "" : s.label + " ± sd", x, std::move(lo), std::move(hi), c).in_legend = false;
  }
  if (s.kind == SeriesSpec::Kind::line) {
    plot::LineSeries& l = p.add_line(s.label, std::move(x), std::move(y), s.stroke);
    l.markers = true;
    l.marker = s.marker;
    l.marker_size_pt = s.marker_size_pt;
  } else {
    p.add_scatter(s.label, std::move(x), std::move(y), s.stroke.color, s.marker).size_pt = s.marker_size_pt;
  }
}

}  // namespace

plot::Figure build_figure(const FigureSpec& spec, const RunTables& all) {
  if (spec.kind != FigureKind::plot)
    throw Error(
        fmt::format("{}: figure '{}' is a contact sheet (kind = \"sheet\"), not a plot: it is drawn from saved runs "
                    "with a GL context (reports/sheet_figure.h)",
                    spec.source, spec.name));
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
      if (!s.sweep.empty()) {
        add_sweep_series(spec, s, all, key, p);
        continue;
      }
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
