// SPDX-License-Identifier: MIT
// The [[panel]]s of a plot definition (figure_def.h): axes, series, spans and reference lines.
#include <fmt/core.h>

#include <algorithm>
#include <toml++/toml.h>

#include "reports/figure_def_parse.h"
#include "reports/run_table.h"

namespace gs::reports::detail {

namespace {

plot::Stroke stroke(const TomlReader& r, const toml::table& t, const std::string& p, plot::Stroke def) {
  if (auto c = r.parsed(t, "color", p, plot::parse_color)) def.color = *c;
  def.width_pt = r.num(t, "width", p, def.width_pt);
  if (def.width_pt <= 0) r.fail(t.get("width"), p + "width", "must be positive");
  if (auto d = r.parsed(t, "dash", p, plot::parse_dash)) def.dash = *d;
  return def;
}

void check_column(const TomlReader& r, const toml::table& t, const char* key, const std::string& p,
                  const std::string& column) {
  const auto& cols = run_table_columns();
  if (std::find(cols.begin(), cols.end(), column) == cols.end()) {
    std::string list;
    for (const auto& c : cols) list += (list.empty() ? "" : ", ") + c;
    r.fail(t.get(key), p + key, fmt::format("unknown column '{}' (columns: {})", column, list));
  }
}

/// The keys only a sweep series takes: which statistic of each run is plotted, over which window.
void parse_sweep_series(const TomlReader& r, const toml::table& st, const std::string& q, const FigureSpec& f,
                        SeriesSpec& s) {
  s.sweep = r.str(st, "sweep", q);
  if (!f.find_sweep(s.sweep)) r.fail(st.get("sweep"), q + "sweep", fmt::format("no [[sweep]] has id '{}'", s.sweep));
  if (st.get("x")) r.fail(st.get("x"), q + "x", "a sweep series plots against its parameter; x is not used");
  std::string stat = r.str(st, "stat", q, "final");
  static const std::pair<const char*, SweepStat> kStats[] = {
      {"final", SweepStat::final}, {"mean", SweepStat::mean},   {"max", SweepStat::max},
      {"min", SweepStat::min},     {"slope", SweepStat::slope}, {"time_to", SweepStat::time_to}};
  bool found = false;
  for (const auto& [name, v] : kStats)
    if (stat == name) {
      s.stat = v;
      found = true;
    }
  if (!found)
    r.fail(st.get("stat"), q + "stat", fmt::format("'{}' is not one of final, mean, max, min, slope, time_to", stat));
  s.from_s = r.num(st, "from_s", q, s.from_s);
  s.to_s = r.num(st, "to_s", q, s.to_s);
  if (!(s.from_s < s.to_s)) r.fail(st.get("to_s"), q + "to_s", "must be greater than from_s");
  if (s.stat == SweepStat::time_to && !st.get("threshold"))
    r.fail(&st, q + "threshold", "stat = \"time_to\" needs a threshold");
  s.threshold = r.num(st, "threshold", q, 0);
}

/// One [[panel.series]]: a run's columns, or a statistic of each run of a sweep.
SeriesSpec parse_series(const TomlReader& r, const toml::table& st, const std::string& q, const FigureSpec& f) {
  r.known(st, {"run",      "sweep", "x",          "y",     "x_scale", "x_offset", "y_scale",
               "y_offset", "label", "color",      "width", "dash",    "kind",     "marker",
               "size",     "band",  "band_color", "stat",  "from_s",  "to_s",     "threshold"},
          q);
  SeriesSpec s;
  s.line = r.line(st);
  if (st.get("run") && st.get("sweep")) r.fail(st.get("sweep"), q + "sweep", "give run or sweep, not both");
  if (st.get("sweep")) {
    parse_sweep_series(r, st, q, f, s);
  } else {
    for (const char* k : {"stat", "from_s", "to_s", "threshold"})
      if (st.get(k)) r.fail(st.get(k), q + k, "only sweep series take this key");
    s.run = r.str(st, "run", q, {}, true);
    check_run(r, f, st, q, s.run);
    s.x.column = r.str(st, "x", q, "t_s");
    check_column(r, st, "x", q, s.x.column);
  }
  s.y.column = r.str(st, "y", q, {}, true);
  check_column(r, st, "y", q, s.y.column);
  s.x.scale = r.num(st, "x_scale", q, 1);
  s.x.offset = r.num(st, "x_offset", q, 0);
  s.y.scale = r.num(st, "y_scale", q, 1);
  s.y.offset = r.num(st, "y_offset", q, 0);
  s.label = r.str(st, "label", q);
  s.stroke = stroke(r, st, q, s.stroke);
  std::string kind = r.str(st, "kind", q, "line");
  if (kind == "line") s.kind = SeriesSpec::Kind::line;
  else if (kind == "scatter") s.kind = SeriesSpec::Kind::scatter;
  else r.fail(st.get("kind"), q + "kind", fmt::format("'{}' is not line or scatter", kind));
  if (auto m = r.parsed(st, "marker", q, plot::parse_marker)) s.marker = *m;
  s.marker_size_pt = r.num(st, "size", q, s.marker_size_pt);
  if (s.marker_size_pt <= 0) r.fail(st.get("size"), q + "size", "must be positive");
  s.band = r.boolean(st, "band", q, false);
  s.band_color = r.parsed(st, "band_color", q, plot::parse_color);
  return s;
}

/// One [[panel.span]]: shaded where a 0/1 column of a run is 1.
SpanSpec parse_span(const TomlReader& r, const toml::table& st, const std::string& q, const FigureSpec& f) {
  r.known(st, {"run", "column", "x", "x_scale", "x_offset", "label", "color"}, q);
  SpanSpec s;
  s.line = r.line(st);
  s.run = r.str(st, "run", q, {}, true);
  check_run(r, f, st, q, s.run);
  s.column = r.str(st, "column", q, s.column);
  check_column(r, st, "column", q, s.column);
  s.x = r.str(st, "x", q, s.x);
  check_column(r, st, "x", q, s.x);
  s.x_scale = r.num(st, "x_scale", q, 1);
  s.x_offset = r.num(st, "x_offset", q, 0);
  s.label = r.str(st, "label", q);
  if (auto c = r.parsed(st, "color", q, plot::parse_color)) s.color = *c;
  return s;
}

/// One [[panel.hline]] or [[panel.vline]] (key "hline" or "vline").
RefLineSpec parse_ref_line(const TomlReader& r, const toml::table& lt, const std::string& q, const char* key) {
  r.known(lt, {"value", "label", "color", "width", "dash"}, q);
  RefLineSpec l;
  l.orientation = key[0] == 'h' ? plot::RefLine::Orientation::horizontal : plot::RefLine::Orientation::vertical;
  if (!lt.get("value")) r.fail(&lt, q + "value", "is required");
  l.value = r.num(lt, "value", q, 0);
  l.label = r.str(lt, "label", q);
  l.stroke = stroke(r, lt, q, l.stroke);
  return l;
}

/// One [[panel]]: its axes, then its series, spans and reference lines.
PanelSpec parse_panel(const TomlReader& r, const toml::table& t, const std::string& p, const FigureSpec& f) {
  r.known(t,
          {"title", "x_label", "y_label", "x_csv", "y_csv", "x_min", "x_max", "y_min", "y_max", "legend", "grid",
           "series", "span", "hline", "vline"},
          p);
  PanelSpec ps;
  ps.title = r.str(t, "title", p);
  ps.x_label = r.str(t, "x_label", p);
  ps.y_label = r.str(t, "y_label", p);
  ps.x_csv = r.str(t, "x_csv", p);
  ps.y_csv = r.str(t, "y_csv", p);
  ps.x_min = r.opt_num(t, "x_min", p);
  ps.x_max = r.opt_num(t, "x_max", p);
  ps.y_min = r.opt_num(t, "y_min", p);
  ps.y_max = r.opt_num(t, "y_max", p);
  if (ps.x_min && ps.x_max && !(*ps.x_min < *ps.x_max))
    r.fail(t.get("x_max"), p + "x_max", "must be greater than x_min");
  if (ps.y_min && ps.y_max && !(*ps.y_min < *ps.y_max))
    r.fail(t.get("y_max"), p + "y_max", "must be greater than y_min");
  if (auto l = r.parsed(t, "legend", p, plot::parse_legend_position)) ps.legend = *l;
  ps.grid = r.boolean(t, "grid", p, false);

  auto series = r.tables(t, "series", p);
  for (std::size_t k = 0; k < series.size(); ++k)
    ps.series.push_back(parse_series(r, *series[k], fmt::format("{}series[{}].", p, k + 1), f));
  auto spans = r.tables(t, "span", p);
  for (std::size_t k = 0; k < spans.size(); ++k)
    ps.spans.push_back(parse_span(r, *spans[k], fmt::format("{}span[{}].", p, k + 1), f));
  for (const char* key : {"hline", "vline"}) {
    auto lines = r.tables(t, key, p);
    for (std::size_t k = 0; k < lines.size(); ++k)
      ps.ref_lines.push_back(parse_ref_line(r, *lines[k], fmt::format("{}{}[{}].", p, key, k + 1), key));
  }
  if (ps.series.empty() && ps.ref_lines.empty())
    r.fail(&t, p + "series", "a panel needs at least one [[panel.series]] or reference line");
  return ps;
}

}  // namespace

/// The [[panel]]s of a plot, into f.panels.
void parse_panels(const TomlReader& r, const toml::table& doc, FigureSpec& f) {
  auto panels = r.tables(doc, "panel", "");
  if (panels.empty()) r.fail(&doc, "panel", "at least one [[panel]] is required");
  for (std::size_t i = 0; i < panels.size(); ++i)
    f.panels.push_back(parse_panel(r, *panels[i], fmt::format("panel[{}].", i + 1), f));
}

}  // namespace gs::reports::detail
