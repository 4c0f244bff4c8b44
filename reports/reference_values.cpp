// SPDX-License-Identifier: MIT
#include "reports/reference_values.h"

#include <fmt/core.h>

#include <algorithm>
#include <optional>
#include <set>
#include <toml++/toml.h>

#include "core/toml_parse.h"
#include "reports/toml_reader.h"

namespace gs::reports {

const PushingPoint* find_pushing_point(const std::vector<PushingPoint>& points, double c) {
  for (const PushingPoint& p : points)
    if (p.c == c) return &p;
  return nullptr;
}

namespace {

// Bounds that no sensible value reaches: they catch a misplaced digit, not a choice.
constexpr double kMaxTime_s = 1e5, kMaxForce_N = 1e6, kMaxLength_m = 1e4;

/// key = [{ c = ..., label = "..." }, ...]: non-empty, c in (0, 1], c and label each unique.
std::vector<PushingPoint> pushing_points(const TomlReader& r, const toml::table& t, const std::string& p) {
  const std::string key = p + "pushing_points";
  const auto rows = r.tables(t, "pushing_points", p);
  if (rows.empty()) r.fail(t.get("pushing_points") ? t.get("pushing_points") : &t, key, "needs at least one point");
  std::vector<PushingPoint> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string q = fmt::format("{}[{}].", key, i + 1);
    r.known(*rows[i], {"c", "label"}, q);
    PushingPoint pt;
    pt.c = r.num_in(*rows[i], "c", q, 0, 1);
    if (pt.c == 0) r.fail(rows[i]->get("c"), q + "c", "must be in (0, 1] (a fraction of the door length)");
    pt.label = r.text(*rows[i], "label", q);
    for (const PushingPoint& o : out) {
      if (o.c == pt.c) r.fail(rows[i]->get("c"), q + "c", fmt::format("C = {} is given twice", pt.c));
      if (o.label == pt.label) r.fail(rows[i]->get("label"), q + "label", fmt::format("'{}' is given twice", pt.label));
    }
    out.push_back(std::move(pt));
  }
  return out;
}

/// A number that must be the c of one of `points` (named by `of`).
double point_c(const TomlReader& r, const toml::table& t, const char* key, const std::string& p,
               const std::vector<PushingPoint>& points, const char* of) {
  const double c = r.num_in(t, key, p, 0, 1);
  if (!find_pushing_point(points, c)) r.fail(t.get(key), p + key, fmt::format("C = {} is not one of {}", c, of));
  return c;
}

ClaimText claim_text(const TomlReader& r, const toml::table& t, const std::string& p) {
  return {r.text(t, "section", p), r.text(t, "claim", p)};
}

OriginalSource original_source(const TomlReader& r, const toml::table& t, const std::string& p) {
  return {r.text(t, "source", p), r.text(t, "band", p)};
}

/// Fails unless lo <= value <= hi, naming the key of `value`.
void check_band(const TomlReader& r, const toml::table& t, const std::string& p, const char* min_key,
                const char* value_key, double lo, double value, double hi) {
  if (!(lo <= hi))
    r.fail(t.get(min_key), p + min_key, fmt::format("the band [{}, {}] is empty: min exceeds max", lo, hi));
  if (value < lo || value > hi)
    r.fail(t.get(value_key), p + value_key, fmt::format("{} is outside its band [{}, {}]", value, lo, hi));
}

/// key = [c, ...]: non-empty, each in (0, 1], strictly increasing.
std::vector<double> c_list(const TomlReader& r, const toml::table& t, const char* key, const std::string& p) {
  const toml::node* n = t.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || a->empty()) r.fail(n ? n : &t, p + key, "must be a non-empty array of numbers in (0, 1]");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    const std::optional<double> c = e.value<double>();
    if (!c || !(*c > 0 && *c <= 1)) r.fail(&e, p + key, "must be numbers in (0, 1] (fractions of the door length)");
    if (!out.empty() && *c <= out.back()) r.fail(&e, p + key, "must be strictly increasing");
    out.push_back(*c);
  }
  return out;
}

void parse_statistics(const TomlReader& r, const toml::table& doc, ReferenceValues& v) {
  const toml::table& t = r.table(doc, "statistics", "");
  const std::string p = "statistics.";
  r.known(t, {"seeds", "quick_seeds", "level", "bootstrap_resamples", "bootstrap_seed", "min_reached_fraction"}, p);
  auto& s = v.statistics;
  s.seeds = static_cast<int>(r.integer_in(t, "seeds", p, 2, 100000));
  s.quick_seeds = static_cast<int>(r.integer_in(t, "quick_seeds", p, 2, 100000));
  s.level = r.num_in(t, "level", p, 0.5, 0.999);
  s.bootstrap_resamples = static_cast<long>(r.integer_in(t, "bootstrap_resamples", p, 100, 10000000));
  s.bootstrap_seed = static_cast<unsigned long long>(r.integer_in(t, "bootstrap_seed", p, 0, 1LL << 62));
  s.min_reached_fraction = r.num_in(t, "min_reached_fraction", p, 0, 1);
}

void parse_runs(const TomlReader& r, const toml::table& doc, ReferenceValues& v) {
  {
    const toml::table& t = r.table(doc, "door", "");
    const std::string p = "door.";
    r.known(t, {"pushing_points", "sweep_c", "quick_sweep_c", "brownian_force_N", "rate_from_s", "rate_to_s"}, p);
    v.door.pushing_points = pushing_points(r, t, p);
    v.door.sweep_c = c_list(r, t, "sweep_c", p);
    v.door.quick_sweep_c = c_list(r, t, "quick_sweep_c", p);
    v.door.brownian_force_N = r.num_in(t, "brownian_force_N", p, 0, kMaxForce_N);
    v.door.rate_from_s = r.num_in(t, "rate_from_s", p, 0, kMaxTime_s);
    v.door.rate_to_s = r.num_in(t, "rate_to_s", p, 0, kMaxTime_s);
    if (!(v.door.rate_from_s < v.door.rate_to_s))
      r.fail(t.get("rate_to_s"), p + "rate_to_s", "must be greater than rate_from_s");
  }
  {
    const toml::table& t = r.table(doc, "translation", "");
    const std::string p = "translation.";
    r.known(t, {"start_tilts_deg", "duration_s"}, p);
    v.translation.duration_s = r.num_in(t, "duration_s", p, 1, kMaxTime_s);
    const toml::node* n = t.get("start_tilts_deg");
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a || a->empty()) r.fail(n ? n : &t, p + "start_tilts_deg", "must be a non-empty array of integers (degrees)");
    for (const toml::node& e : *a) {
      if (!e.is_integer() || e.as_integer()->get() < -90 || e.as_integer()->get() > 90)
        r.fail(&e, p + "start_tilts_deg", "must be integers in [-90, 90] (degrees)");
      const int tilt = static_cast<int>(e.as_integer()->get());
      if (std::count(v.translation.start_tilts_deg.begin(), v.translation.start_tilts_deg.end(), tilt))
        r.fail(&e, p + "start_tilts_deg", fmt::format("{}° is given twice", tilt));
      v.translation.start_tilts_deg.push_back(tilt);
    }
  }
  {
    const toml::table& t = r.table(doc, "tasks", "");
    const std::string p = "tasks.";
    r.known(
        t,
        {"brownian_force_N", "line_s", "quick_line_s", "pose_s", "quick_pose_s", "pose_naive_s", "quick_pose_naive_s"},
        p);
    auto& k = v.tasks;
    k.brownian_force_N = r.num_in(t, "brownian_force_N", p, 0, kMaxForce_N);
    k.line_s = r.num_in(t, "line_s", p, 1, kMaxTime_s);
    k.quick_line_s = r.num_in(t, "quick_line_s", p, 1, kMaxTime_s);
    k.pose_s = r.num_in(t, "pose_s", p, 1, kMaxTime_s);
    k.quick_pose_s = r.num_in(t, "quick_pose_s", p, 1, kMaxTime_s);
    k.pose_naive_s = r.num_in(t, "pose_naive_s", p, 1, kMaxTime_s);
    k.quick_pose_naive_s = r.num_in(t, "quick_pose_naive_s", p, 1, kMaxTime_s);
  }
  {
    const toml::table& t = r.table(doc, "rig_door", "");
    const std::string p = "rig_door.";
    r.known(t, {"pushing_points", "duration_s", "quick_duration_s"}, p);
    v.rig_door.pushing_points = pushing_points(r, t, p);
    v.rig_door.duration_s = r.num_in(t, "duration_s", p, 0, kMaxTime_s);
    if (v.rig_door.duration_s == 0) r.fail(t.get("duration_s"), p + "duration_s", "must be positive");
    v.rig_door.quick_duration_s = r.num_in(t, "quick_duration_s", p, 1, kMaxTime_s);
  }
}

/// claim.ID: which door pushing point is fastest, among which others.
void parse_fastest(const TomlReader& r, const toml::table& claims, const char* id,
                   const std::vector<PushingPoint>& door, ReferenceValues::FastestTurning& out) {
  const std::string p = fmt::format("claim.{}.", id);
  const toml::table& t = r.table(claims, id, "claim.");
  r.known(t, {"section", "claim", "fastest_c", "among_c"}, p);
  out.text = claim_text(r, t, p);
  out.fastest_c = point_c(r, t, "fastest_c", p, door, "door.pushing_points");
  out.among_c = c_list(r, t, "among_c", p);
  for (double c : out.among_c)
    if (!find_pushing_point(door, c))
      r.fail(t.get("among_c"), p + "among_c", fmt::format("C = {} is not one of door.pushing_points", c));
  if (std::find(out.among_c.begin(), out.among_c.end(), out.fastest_c) == out.among_c.end() || out.among_c.size() < 2)
    r.fail(t.get("among_c"), p + "among_c", "must hold fastest_c and at least one other point");
}

void parse_claims(const TomlReader& r, const toml::table& doc, ReferenceValues& v) {
  const toml::table& claims = r.table(doc, "claim", "");
  r.known(claims,
          {"fastest_turning", "original_fastest", "end_loses_robots", "dtheta_converges", "line_reached",
           "pose_reached", "perpendicular_splits_less", "rig_half_turns_door"},
          "claim.");
  const auto& door = v.door.pushing_points;
  const auto& rig = v.rig_door.pushing_points;
  parse_fastest(r, claims, "fastest_turning", door, v.fastest_turning);
  parse_fastest(r, claims, "original_fastest", door, v.original_fastest);
  {
    const std::string p = "claim.end_loses_robots.";
    const toml::table& t = r.table(claims, "end_loses_robots", "claim.");
    r.known(t, {"section", "claim", "end_c", "compare_c"}, p);
    v.end_loses_robots.text = claim_text(r, t, p);
    v.end_loses_robots.end_c = point_c(r, t, "end_c", p, door, "door.pushing_points");
    v.end_loses_robots.compare_c = point_c(r, t, "compare_c", p, door, "door.pushing_points");
    if (v.end_loses_robots.end_c == v.end_loses_robots.compare_c)
      r.fail(t.get("compare_c"), p + "compare_c", "must differ from end_c");
  }
  {
    const std::string p = "claim.dtheta_converges.";
    const toml::table& t = r.table(claims, "dtheta_converges", "claim.");
    r.known(t, {"section", "claim", "final_abs_dtheta_deg"}, p);
    v.dtheta_converges.text = claim_text(r, t, p);
    v.dtheta_converges.final_abs_dtheta_deg = r.num_in(t, "final_abs_dtheta_deg", p, 0, 180);
  }
  for (auto [key, text] : {std::pair{"line_reached", &v.line_reached}, std::pair{"pose_reached", &v.pose_reached},
                           std::pair{"perpendicular_splits_less", &v.perpendicular_splits_less}}) {
    const std::string p = fmt::format("claim.{}.", key);
    const toml::table& t = r.table(claims, key, "claim.");
    r.known(t, {"section", "claim"}, p);
    *text = claim_text(r, t, p);
  }
  {
    const std::string p = "claim.rig_half_turns_door.";
    const toml::table& t = r.table(claims, "rig_half_turns_door", "claim.");
    r.known(t, {"section", "claim", "further_c", "than_c"}, p);
    v.rig_half_turns_door.text = claim_text(r, t, p);
    v.rig_half_turns_door.further_c = point_c(r, t, "further_c", p, rig, "rig_door.pushing_points");
    v.rig_half_turns_door.than_c = point_c(r, t, "than_c", p, rig, "rig_door.pushing_points");
    if (v.rig_half_turns_door.further_c == v.rig_half_turns_door.than_c)
      r.fail(t.get("than_c"), p + "than_c", "must differ from further_c");
  }
}

void parse_door_angle(const TomlReader& r, const toml::table& original, ReferenceValues& v) {
  const std::string p = "original.door_angle.";
  const toml::table& t = r.table(original, "door_angle", "original.");
  r.known(t, {"source", "band", "values"}, p);
  v.door_angle.source = original_source(r, t, p);
  const auto rows = r.tables(t, "values", p);
  if (rows.empty()) r.fail(&t, p + "values", "needs at least one value");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const toml::table& e = *rows[i];
    const std::string q = fmt::format("{}values[{}].", p, i + 1);
    r.known(e, {"c", "t_s", "median_deg", "min_deg", "max_deg"}, q);
    DoorAngleBand b;
    b.c = point_c(r, e, "c", q, v.door.pushing_points, "door.pushing_points (the runs the report makes)");
    b.t_s = r.num_in(e, "t_s", q, 0, kMaxTime_s);
    b.median_deg = r.num_in(e, "median_deg", q, -360, 360);
    b.min_deg = r.num_in(e, "min_deg", q, -360, 360);
    b.max_deg = r.num_in(e, "max_deg", q, -360, 360);
    check_band(r, e, q, "min_deg", "median_deg", b.min_deg, b.median_deg, b.max_deg);
    v.door_angle.values.push_back(b);
  }
}

void parse_translation_x(const TomlReader& r, const toml::table& original, ReferenceValues& v) {
  const std::string p = "original.translation_x.";
  const toml::table& t = r.table(original, "translation_x", "original.");
  r.known(t, {"source", "band", "t_s", "min_m", "max_m", "values"}, p);
  auto& tx = v.translation_x;
  tx.source = original_source(r, t, p);
  tx.t_s = r.num_in(t, "t_s", p, 0, kMaxTime_s);
  tx.min_m = r.num_in(t, "min_m", p, -kMaxLength_m, kMaxLength_m);
  tx.max_m = r.num_in(t, "max_m", p, -kMaxLength_m, kMaxLength_m);
  if (!(tx.min_m <= tx.max_m)) r.fail(t.get("max_m"), p + "max_m", "must not be below min_m");
  const auto rows = r.tables(t, "values", p);
  if (rows.empty()) r.fail(&t, p + "values", "needs at least one value");
  const auto& tilts = v.translation.start_tilts_deg;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const toml::table& e = *rows[i];
    const std::string q = fmt::format("{}values[{}].", p, i + 1);
    r.known(e, {"tilt_deg", "x_m"}, q);
    TranslationX x;
    x.tilt_deg = static_cast<int>(r.integer_in(e, "tilt_deg", q, -90, 90));
    if (std::find(tilts.begin(), tilts.end(), x.tilt_deg) == tilts.end())
      r.fail(e.get("tilt_deg"), q + "tilt_deg",
             fmt::format("{}° is not one of translation.start_tilts_deg (the runs the report makes)", x.tilt_deg));
    x.x_m = r.num_in(e, "x_m", q, -kMaxLength_m, kMaxLength_m);
    check_band(r, e, q, "min_m", "x_m", tx.min_m, x.x_m, tx.max_m);
    tx.values.push_back(x);
  }
}

void parse_orientation_first_target(const TomlReader& r, const toml::table& original, ReferenceValues& v) {
  const std::string p = "original.orientation_first_target.";
  const toml::table& t = r.table(original, "orientation_first_target", "original.");
  r.known(t, {"source", "band", "within_deg", "steps_per_s", "original_step", "min_step", "max_step"}, p);
  auto& o = v.orientation_first_target;
  o.source = original_source(r, t, p);
  o.within_deg = r.num_in(t, "within_deg", p, 0, 180);
  if (o.within_deg == 0) r.fail(t.get("within_deg"), p + "within_deg", "must be positive");
  o.steps_per_s = r.num_in(t, "steps_per_s", p, 0, 1e6);
  if (o.steps_per_s == 0) r.fail(t.get("steps_per_s"), p + "steps_per_s", "must be positive");
  constexpr long long kMaxStep = 100000000;
  o.original_step = static_cast<long>(r.integer_in(t, "original_step", p, 0, kMaxStep));
  o.min_step = static_cast<long>(r.integer_in(t, "min_step", p, 0, kMaxStep));
  o.max_step = static_cast<long>(r.integer_in(t, "max_step", p, 0, kMaxStep));
  check_band(r, t, p, "min_step", "original_step", double(o.min_step), double(o.original_step), double(o.max_step));
}

void parse_line_x(const TomlReader& r, const toml::table& original, ReferenceValues& v) {
  const std::string p = "original.line_x.";
  const toml::table& t = r.table(original, "line_x", "original.");
  r.known(t, {"source", "band", "values"}, p);
  v.line_x.source = original_source(r, t, p);
  const auto rows = r.tables(t, "values", p);
  if (rows.empty()) r.fail(&t, p + "values", "needs at least one value");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const toml::table& e = *rows[i];
    const std::string q = fmt::format("{}values[{}].", p, i + 1);
    r.known(e, {"t_s", "rerun_x_m", "log_x_m"}, q);
    LineX x;
    x.t_s = r.num_in(e, "t_s", q, 0, kMaxTime_s);
    x.rerun_x_m = r.num_in(e, "rerun_x_m", q, -kMaxLength_m, kMaxLength_m);
    x.log_x_m = r.num_in(e, "log_x_m", q, -kMaxLength_m, kMaxLength_m);
    v.line_x.values.push_back(x);
  }
}

}  // namespace

ReferenceValues parse_reference_values(const std::string& text, const std::string& source) {
  const TomlReader r(source);
  const toml::table doc = parse_toml_text(text, source, 1);
  r.known(doc, {"statistics", "door", "translation", "tasks", "rig_door", "claim", "original"}, "");
  ReferenceValues v;
  parse_statistics(r, doc, v);
  parse_runs(r, doc, v);
  parse_claims(r, doc, v);
  const toml::table& original = r.table(doc, "original", "");
  r.known(original, {"door_angle", "translation_x", "orientation_first_target", "line_x"}, "original.");
  parse_door_angle(r, original, v);
  parse_translation_x(r, original, v);
  parse_orientation_first_target(r, original, v);
  parse_line_x(r, original, v);
  return v;
}

const ReferenceValues& reference_values() {
  static const ReferenceValues values =
      parse_reference_values(reference_values_toml(), "reports/reference_values.toml");
  return values;
}

}  // namespace gs::reports
