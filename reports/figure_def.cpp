// SPDX-License-Identifier: MIT
#include "reports/figure_def.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "core/toml_parse.h"
#include "reports/run_table.h"
#include "reports/toml_reader.h"

namespace gs::reports {

const RunSpec* FigureSpec::find_run(const std::string& id) const {
  for (const RunSpec& r : runs)
    if (r.id == id) return &r;
  return nullptr;
}

const SweepSpec* FigureSpec::find_sweep(const std::string& id) const {
  for (const SweepSpec& w : sweeps)
    if (w.id == id) return &w;
  return nullptr;
}

namespace {

// Most simulations (runs x seeds) one figure may ask for (README, "Input limits").
constexpr double kMaxFigureSimulations = 100000;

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

void check_run(const TomlReader& r, const FigureSpec& f, const toml::table& t, const std::string& p,
               const std::string& id) {
  if (!f.find_run(id)) r.fail(t.get("run"), p + "run", fmt::format("no [[run]] has id '{}'", id));
}

// Largest tile side and sheet of a contact sheet (the sheet is held in memory as RGB).
constexpr double kMaxTilePx = 4096, kMaxSheetPixels = 100e6;
constexpr std::size_t kMaxSheetTimes = 64;

/// An integer-valued number in [lo, hi] (TOML 3 or 3.0).
int integer_in(const TomlReader& r, const toml::table& t, const char* key, const std::string& p, int def, int lo,
               int hi) {
  const double v = r.num(t, key, p, def);
  if (v < lo || v > hi || v != std::floor(v))
    r.fail(t.get(key), p + key, fmt::format("must be an integer in [{}, {}]", lo, hi));
  return static_cast<int>(v);
}

/// An array of finite numbers in [lo, hi]; absent: empty.
std::vector<double> numbers_in(const TomlReader& r, const toml::table& t, const char* key, const std::string& p,
                               double lo, double hi, const char* range) {
  std::vector<double> out;
  const toml::node* n = t.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) r.fail(n, p + key, fmt::format("must be an array of numbers {}", range));
  if (a->size() > kMaxSheetTimes)
    r.fail(n, p + key, fmt::format("has {} entries; at most {}", a->size(), kMaxSheetTimes));
  for (const toml::node& e : *a) {
    double v;
    if (e.is_integer()) v = static_cast<double>(e.as_integer()->get());
    else if (e.is_floating_point()) v = e.as_floating_point()->get();
    else r.fail(&e, p + key, fmt::format("must be an array of numbers {}", range));
    if (!std::isfinite(v) || v < lo || v > hi)
      r.fail(&e, p + key, fmt::format("{} is not a finite number {}", v, range));
    out.push_back(v);
  }
  return out;
}

void parse_sheet(const TomlReader& r, const toml::table& doc, const std::vector<const toml::table*>& runs,
                 FigureSpec& f) {
  const toml::node* n = doc.get("sheet");
  if (!n) r.fail(&doc, "sheet", "a contact sheet (kind = \"sheet\") needs a [sheet] table");
  if (!n->is_table()) r.fail(n, "sheet", "must be a table ([sheet])");
  const toml::table& t = *n->as_table();
  const std::string p = "sheet.";
  r.known(t,
          {"tile_width_px", "tile_height_px", "times_s", "fractions", "round_s", "target_switches", "switch_min_gap",
           "row"},
          p);
  SheetSpec& s = f.sheet;
  s.line = r.line(t);
  s.tile_width_px = integer_in(r, t, "tile_width_px", p, s.tile_width_px, 16, int(kMaxTilePx));
  s.tile_height_px = integer_in(r, t, "tile_height_px", p, s.tile_height_px, 16, int(kMaxTilePx));
  s.times_s = numbers_in(r, t, "times_s", p, 0, 1e9, "(seconds, >= 0)");
  s.fractions = numbers_in(r, t, "fractions", p, 0, 1, "in [0, 1] (of the run's length)");
  s.round_s = r.num(t, "round_s", p, s.round_s);
  if (s.round_s < 0) r.fail(t.get("round_s"), p + "round_s", "must be >= 0 (0: not rounded)");
  s.target_switches = integer_in(r, t, "target_switches", p, 0, 0, int(kMaxSheetTimes));
  s.switch_min_gap = r.num(t, "switch_min_gap", p, s.switch_min_gap);
  if (s.switch_min_gap < 0 || s.switch_min_gap >= 1)
    r.fail(t.get("switch_min_gap"), p + "switch_min_gap", "must be in [0, 1) (a fraction of the run's length)");
  if (t.get("switch_min_gap") && s.target_switches == 0)
    r.fail(t.get("switch_min_gap"), p + "switch_min_gap", "only used with target_switches > 0");
  const std::size_t times = s.times_s.size() + s.fractions.size() + static_cast<std::size_t>(s.target_switches);
  if (times == 0)
    r.fail(&t, p + "times_s", "a sheet needs at least one time: give times_s, fractions or target_switches");
  if (times > kMaxSheetTimes)
    r.fail(&t, p + "times_s",
           fmt::format("{} times (times_s, fractions and target_switches); at most {}", times, kMaxSheetTimes));

  auto rows = r.tables(t, "row", p);
  if (rows.empty()) r.fail(&t, p + "row", "at least one [[sheet.row]] is required");
  std::set<std::string> used;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const toml::table& rt = *rows[i];
    const std::string q = fmt::format("{}row[{}].", p, i + 1);
    r.known(rt, {"run", "label"}, q);
    SheetRowSpec row;
    row.line = r.line(rt);
    row.run = r.str(rt, "run", q, {}, true);
    check_run(r, f, rt, q, row.run);
    row.label = r.str(rt, "label", q);
    used.insert(row.run);
    s.rows.push_back(std::move(row));
    // The sheet is one RGB image in memory: bound it before anything is rendered.
    const double w = double(times) * (s.tile_width_px + 8) + 8, h = double(s.rows.size()) * (s.tile_height_px + 8) + 8;
    if (w * h > kMaxSheetPixels)
      r.fail(&rt, q + "run",
             fmt::format("the sheet would be {:.0f} x {:.0f} pixels, more than {:.0f} million", w, h,
                         kMaxSheetPixels / 1e6));
  }
  for (std::size_t i = 0; i < f.runs.size(); ++i)
    if (!used.count(f.runs[i].id))
      r.fail(runs[i], fmt::format("run[{}].id", i + 1), fmt::format("run '{}' is on no [[sheet.row]]", f.runs[i].id));
}

/// Reads the [figure] table: the kind first (a sheet refuses the keys of a plot and a plot the
/// [sheet] table), then the name, labels, size, quick-mode bounds and place on the page.
void parse_figure_table(const TomlReader& r, const toml::table& doc, FigureSpec& f) {
  const toml::node* fig_node = doc.get("figure");
  if (!fig_node || !fig_node->is_table()) r.fail(&doc, "figure", "a [figure] table is required");
  const toml::table& ft = *fig_node->as_table();
  r.known(ft,
          {"name", "kind", "title", "caption", "width_pt", "height_pt", "share_x", "quick_duration_s", "quick_seeds",
           "section", "order"},
          "figure.");
  const std::string kind = r.str(ft, "kind", "figure.", "plot");
  if (kind == "sheet") f.kind = FigureKind::sheet;
  else if (kind != "plot")
    r.fail(ft.get("kind"), "figure.kind", fmt::format("'{}' is neither \"plot\" nor \"sheet\"", kind));
  if (f.kind == FigureKind::sheet) {
    // Keys that only mean something for a plot are refused, not ignored.
    for (const char* k : {"width_pt", "height_pt", "share_x", "quick_seeds"})
      if (ft.get(k))
        r.fail(ft.get(k), std::string("figure.") + k,
               "a contact sheet (kind = \"sheet\") does not take this key; plots only");
    for (const char* k : {"sweep", "panel"})
      if (doc.get(k))
        r.fail(doc.get(k), k,
               fmt::format("a contact sheet (kind = \"sheet\") has no [[{}]]s; its frames are given by [sheet]", k));
  } else if (doc.get("sheet")) {
    r.fail(doc.get("sheet"), "sheet", "only a contact sheet (figure.kind = \"sheet\") takes a [sheet] table");
  }
  f.name = r.str(ft, "name", "figure.", {}, true);
  if (f.name.empty() || f.name.find_first_of("/\\ ") != std::string::npos)
    r.fail(ft.get("name"), "figure.name", "must be a non-empty file name without '/', '\\' or spaces");
  f.title = r.str(ft, "title", "figure.");
  f.caption = r.str(ft, "caption", "figure.");
  f.width_pt = r.num(ft, "width_pt", "figure.", f.width_pt);
  if (f.width_pt < 100 || f.width_pt > 5000) r.fail(ft.get("width_pt"), "figure.width_pt", "must be in [100, 5000]");
  f.height_pt = r.num(ft, "height_pt", "figure.", f.height_pt);
  if (f.height_pt != 0 && (f.height_pt < 100 || f.height_pt > 5000))
    r.fail(ft.get("height_pt"), "figure.height_pt", "must be 0 (automatic) or in [100, 5000]");
  f.share_x = r.boolean(ft, "share_x", "figure.", f.share_x);
  f.quick_duration_s = r.num(ft, "quick_duration_s", "figure.", f.quick_duration_s);
  if (f.quick_duration_s <= 0) r.fail(ft.get("quick_duration_s"), "figure.quick_duration_s", "must be positive");
  double qs = r.num(ft, "quick_seeds", "figure.", f.quick_seeds);
  if (qs < 1 || qs != std::floor(qs)) r.fail(ft.get("quick_seeds"), "figure.quick_seeds", "must be a positive integer");
  f.quick_seeds = static_cast<int>(qs);
  f.section = r.str(ft, "section", "figure.", f.section);
  if (f.section != "paper" && f.section != "beyond")
    r.fail(ft.get("section"), "figure.section", fmt::format("'{}' is neither \"paper\" nor \"beyond\"", f.section));
  f.order = r.num(ft, "order", "figure.", f.order);
}

/// What the [[run]]s and [[sweep]]s share while they are read: the ids used so far (one
/// namespace for both) and the simulations (runs x seeds) asked for so far.
struct RunContext {
  std::set<std::string> ids;
  double simulations = 0;  ///< bounded by kMaxFigureSimulations
};

/// seeds = [...] or seed_count = N (seeds 1..N); neither: left empty (the scenario's seed).
void read_seeds(const TomlReader& r, const toml::table& t, const std::string& p,
                std::vector<unsigned long long>& seeds) {
  if (t.get("seeds") && t.get("seed_count"))
    r.fail(t.get("seed_count"), p + "seed_count", "give seeds or seed_count, not both");
  if (const toml::node* n = t.get("seeds")) {
    const toml::array* a = n->as_array();
    if (!a || a->empty()) r.fail(n, p + "seeds", "must be a non-empty array of non-negative integers");
    for (const toml::node& e : *a) {
      if (!e.is_integer() || e.as_integer()->get() < 0) r.fail(&e, p + "seeds", "must be non-negative integers");
      seeds.push_back(static_cast<unsigned long long>(e.as_integer()->get()));
    }
  }
  if (t.get("seed_count")) {
    double n = r.num(t, "seed_count", p, 0);
    if (n < 1 || n > 10000 || n != std::floor(n))
      r.fail(t.get("seed_count"), p + "seed_count", "must be an integer in [1, 10000]");
    for (int k = 1; k <= static_cast<int>(n); ++k) seeds.push_back(static_cast<unsigned long long>(k));
  }
}

/// overrides = ["key=value", ...], appended to out.
void read_overrides(const TomlReader& r, const toml::table& t, const std::string& p, std::vector<std::string>& out) {
  if (const toml::node* n = t.get("overrides")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail(n, p + "overrides", "must be an array of \"key=value\" strings");
    for (const toml::node& e : *a) {
      if (!e.is_string()) r.fail(&e, p + "overrides", "must be an array of \"key=value\" strings");
      std::string v(e.as_string()->get());
      if (v.find('=') == std::string::npos) r.fail(&e, p + "overrides", fmt::format("'{}' is not key=value", v));
      out.push_back(std::move(v));
    }
  }
}

/// A run's or sweep's id: non-empty, without brackets (sweeps name their runs "ID[k]"), unique.
std::string read_id(const TomlReader& r, const toml::table& t, const std::string& p, RunContext& ctx) {
  std::string id = r.str(t, "id", p, {}, true);
  if (id.empty() || id.find_first_of("[]") != std::string::npos)
    r.fail(t.get("id"), p + "id", "must be non-empty, without '[' or ']'");
  if (!ctx.ids.insert(id).second) r.fail(t.get("id"), p + "id", fmt::format("id '{}' is used twice", id));
  return id;
}

/// The [[run]] tables, into f.runs.
void parse_runs(const TomlReader& r, const std::vector<const toml::table*>& runs, FigureSpec& f, RunContext& ctx) {
  const bool sheet = f.kind == FigureKind::sheet;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const toml::table& t = *runs[i];
    const std::string p = fmt::format("run[{}].", i + 1);
    r.known(t, {"id", "scenario", "overrides", "seeds", "seed_count"}, p);
    RunSpec run;
    run.line = r.line(t);
    run.id = read_id(r, t, p, ctx);
    run.scenario = r.str(t, "scenario", p, {}, true);
    read_overrides(r, t, p, run.overrides);
    read_seeds(r, t, p, run.seeds);
    if (sheet && run.seeds.size() > 1)
      r.fail(t.get("seeds") ? t.get("seeds") : t.get("seed_count"), p + (t.get("seeds") ? "seeds" : "seed_count"),
             "a contact sheet's row shows one simulation: give at most one seed");
    ctx.simulations += double(std::max<std::size_t>(1, run.seeds.size()));
    if (ctx.simulations > kMaxFigureSimulations)
      r.fail(&t, p + "seed_count",
             fmt::format("the runs so far take the figure past {} simulations (runs x seeds; the report runs them all)",
                         kMaxFigureSimulations));
    f.runs.push_back(std::move(run));
  }
}

/// The [[sweep]] tables, into f.sweeps, each expanded into runs "ID[k]" (one per value) in f.runs.
void parse_sweeps(const TomlReader& r, const std::vector<const toml::table*>& sweeps, FigureSpec& f, RunContext& ctx) {
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const toml::table& t = *sweeps[i];
    const std::string p = fmt::format("sweep[{}].", i + 1);
    r.known(t, {"id", "scenario", "parameter", "values", "overrides", "seeds", "seed_count"}, p);
    SweepSpec w;
    w.line = r.line(t);
    w.id = read_id(r, t, p, ctx);
    RunSpec base;
    base.line = w.line;
    base.scenario = r.str(t, "scenario", p, {}, true);
    w.parameter = r.str(t, "parameter", p, {}, true);
    if (w.parameter.empty() || w.parameter.find('=') != std::string::npos)
      r.fail(t.get("parameter"), p + "parameter", "must be a scenario key such as controller.C");
    const toml::node* vn = t.get("values");
    const toml::array* va = vn ? vn->as_array() : nullptr;
    if (!va || va->empty()) r.fail(vn ? vn : &t, p + "values", "must be a non-empty array of numbers");
    for (const toml::node& e : *va) {
      if (e.is_integer()) w.values.push_back(static_cast<double>(e.as_integer()->get()));
      else if (e.is_floating_point() && std::isfinite(e.as_floating_point()->get()))
        w.values.push_back(e.as_floating_point()->get());
      else r.fail(&e, p + "values", "must be finite numbers");
    }
    read_overrides(r, t, p, base.overrides);
    read_seeds(r, t, p, base.seeds);
    // Each value becomes a run holding the seed list: bound the simulations before expanding.
    ctx.simulations += double(w.values.size()) * double(std::max<std::size_t>(1, base.seeds.size()));
    if (ctx.simulations > kMaxFigureSimulations)
      r.fail(vn, p + "values",
             fmt::format("{} values x {} seeds take the figure past {} simulations (the report runs them all)",
                         w.values.size(), std::max<std::size_t>(1, base.seeds.size()), kMaxFigureSimulations));
    for (std::size_t k = 0; k < w.values.size(); ++k) {
      RunSpec run = base;
      run.id = fmt::format("{}[{}]", w.id, k);
      run.overrides.push_back(fmt::format("{}={}", w.parameter, w.values[k]));
      w.run_ids.push_back(run.id);
      f.runs.push_back(std::move(run));
    }
    f.sweeps.push_back(std::move(w));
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

/// The [[panel]]s of a plot, into f.panels.
void parse_panels(const TomlReader& r, const toml::table& doc, FigureSpec& f) {
  auto panels = r.tables(doc, "panel", "");
  if (panels.empty()) r.fail(&doc, "panel", "at least one [[panel]] is required");
  for (std::size_t i = 0; i < panels.size(); ++i)
    f.panels.push_back(parse_panel(r, *panels[i], fmt::format("panel[{}].", i + 1), f));
}

}  // namespace

FigureSpec parse_figure_spec(const std::string& text, const std::string& source) {
  TomlReader r(source);
  toml::table doc = parse_toml_text(text, source, 1);  // a syntax error names the field too ("run[1].id")
  r.known(doc, {"figure", "run", "sweep", "panel", "sheet"}, "");
  FigureSpec f;
  f.source = source;
  parse_figure_table(r, doc, f);

  const bool sheet = f.kind == FigureKind::sheet;
  const auto runs = r.tables(doc, "run", "");
  const auto sweeps = r.tables(doc, "sweep", "");
  if (runs.empty() && sweeps.empty())
    r.fail(&doc, "run", sheet ? "at least one [[run]] is required" : "at least one [[run]] or [[sweep]] is required");
  RunContext ctx;
  parse_runs(r, runs, f, ctx);
  parse_sweeps(r, sweeps, f, ctx);

  if (sheet) parse_sheet(r, doc, runs, f);
  else parse_panels(r, doc, f);
  return f;
}

FigureSpec load_figure_spec_file(const std::string& path) { return parse_figure_spec(read_text_file(path), path); }

FigureSpec load_figure_spec(const std::string& name) {
  if (name.find('/') != std::string::npos || (name.size() > 5 && name.substr(name.size() - 5) == ".toml"))
    return load_figure_spec_file(name);
  std::string names;
  for (const BuiltinFigure& b : builtin_figures()) {
    if (name == b.name) return parse_figure_spec(b.toml, std::string("builtin:") + b.name);
    names += (names.empty() ? "" : ", ") + std::string(b.name);
  }
  throw Error(fmt::format("unknown figure '{}' (built-in figures: {}; or give a path to a .toml file)", name, names));
}

}  // namespace gs::reports
