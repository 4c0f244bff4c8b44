// SPDX-License-Identifier: MIT
// The [sheet] table of a contact-sheet definition (figure_def.h): tile size, times and rows.
#include <fmt/core.h>

#include <cmath>
#include <set>
#include <toml++/toml.h>

#include "reports/figure_def_parse.h"

namespace gs::reports::detail {

namespace {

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

/// frames = "mode-switches" and max_frames: the times from the run's own mode column, in place
/// of times_s, fractions, round_s and target_switches.
void parse_frames(const TomlReader& r, const toml::table& t, const std::string& p, SheetSpec& s) {
  if (const toml::node* f = t.get("frames")) {
    if (r.str(t, "frames", p) != "mode-switches")
      r.fail(f, p + "frames",
             "must be \"mode-switches\" (or absent: the times are then times_s, fractions and target_switches)");
    s.mode_switches = true;
    for (const char* k : {"times_s", "fractions", "round_s", "target_switches"})
      if (t.get(k)) r.fail(t.get(k), p + k, "not used with frames = \"mode-switches\" (the run gives the times)");
  }
  if (t.get("max_frames") && !s.mode_switches)
    r.fail(t.get("max_frames"), p + "max_frames", "only used with frames = \"mode-switches\"");
  s.max_frames = integer_in(r, t, "max_frames", p, s.max_frames, 2, int(kMaxSheetTimes));
}

}  // namespace

void parse_sheet(const TomlReader& r, const toml::table& doc, const std::vector<const toml::table*>& runs,
                 FigureSpec& f) {
  const toml::node* n = doc.get("sheet");
  if (!n) r.fail(&doc, "sheet", "a contact sheet (kind = \"sheet\") needs a [sheet] table");
  if (!n->is_table()) r.fail(n, "sheet", "must be a table ([sheet])");
  const toml::table& t = *n->as_table();
  const std::string p = "sheet.";
  r.known(t,
          {"tile_width_px", "tile_height_px", "times_s", "fractions", "round_s", "target_switches", "switch_min_gap",
           "frames", "max_frames", "row"},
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
  parse_frames(r, t, p, s);
  s.switch_min_gap = r.num(t, "switch_min_gap", p, s.switch_min_gap);
  if (s.switch_min_gap < 0 || s.switch_min_gap >= 1)
    r.fail(t.get("switch_min_gap"), p + "switch_min_gap", "must be in [0, 1) (a fraction of the run's length)");
  if (t.get("switch_min_gap") && s.target_switches == 0 && !s.mode_switches)
    r.fail(t.get("switch_min_gap"), p + "switch_min_gap",
           "only used with target_switches > 0 or frames = \"mode-switches\"");
  const std::size_t times = s.mode_switches
                                ? static_cast<std::size_t>(s.max_frames)
                                : s.times_s.size() + s.fractions.size() + static_cast<std::size_t>(s.target_switches);
  if (times == 0)
    r.fail(&t, p + "times_s",
           "a sheet needs at least one time: give times_s, fractions, target_switches or frames = \"mode-switches\"");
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

}  // namespace gs::reports::detail
