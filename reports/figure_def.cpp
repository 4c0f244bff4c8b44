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
#include "reports/figure_def_parse.h"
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

namespace detail {

void check_run(const TomlReader& r, const FigureSpec& f, const toml::table& t, const std::string& p,
               const std::string& id) {
  if (!f.find_run(id)) r.fail(t.get("run"), p + "run", fmt::format("no [[run]] has id '{}'", id));
}

}  // namespace detail

namespace {

// Most simulations (runs x seeds) one figure may ask for (README, "Input limits").
constexpr double kMaxFigureSimulations = 100000;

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
      r.fail(t.get("parameter"), p + "parameter", "must be a scenario key such as controller.torque.C");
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

  if (sheet) detail::parse_sheet(r, doc, runs, f);
  else detail::parse_panels(r, doc, f);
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
