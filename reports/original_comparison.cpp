// SPDX-License-Identifier: MIT
// The comparison of the claim runs with the original simulations re-run in simulated time
// (claims.h, "reference"): each quantity measured on a run beside the original's value and its
// band of equally valid outcomes (reports/reference_values.toml, [original.*]).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "reports/claims_detail.h"
#include "reports/run_readback.h"

namespace gs::reports::detail {

namespace {

/// One row of the comparison table.
nlohmann::json comparison_row(const std::string& id, const std::string& quantity, double original, double lo, double hi,
                              const OriginalSource& source, double measured, bool within, const std::string& run) {
  return {{"id", id},
          {"quantity", quantity},
          {"original", original},
          {"original_min", lo},
          {"original_max", hi},
          {"band", source.band},
          {"source", source.source},
          {"measured", measured},
          {"run", run},
          {"verdict", within ? "within" : "outside"}};
}

}  // namespace

void compare_translation_x(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows) {
  const auto& tx = ref.translation_x;
  for (const TranslationX& v : tx.values) {
    const std::string name = translation_run(v.tilt_deg);
    const Trajectory tr = read_trajectory(runs_dir + "/" + name);
    const std::size_t i = row_at(tr, tx.t_s);
    const double x = tr.x_m[i];
    rows.push_back(
        comparison_row(fmt::format("translation_x{}_{}", tx.t_s, tilt_key(v.tilt_deg)),
                       fmt::format("translation, start θ = {}°: object x at t = {:.1f} s (m)", v.tilt_deg, tr.t_s[i]),
                       v.x_m, tx.min_m, tx.max_m, tx.source, x, x >= tx.min_m && x <= tx.max_m, name));
  }
}

void compare_orientation_first_target(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows) {
  const auto& o = ref.orientation_first_target;
  const std::string name = "orientation";
  const Trajectory tr = read_trajectory(runs_dir + "/" + name);
  std::optional<double> reached_s;
  for (std::size_t i = 0; i < tr.t_s.size() && !reached_s; ++i) {
    if (std::isnan(tr.target_theta_rad[i])) continue;
    if (std::abs(tilt_deg(tr.theta_rad[i]) - tilt_deg(tr.target_theta_rad[i])) <= o.within_deg) reached_s = tr.t_s[i];
  }
  const double original = double(o.original_step) / o.steps_per_s, lo = double(o.min_step) / o.steps_per_s,
               hi = double(o.max_step) / o.steps_per_s;
  const double measured = reached_s.value_or(tr.t_s.back());
  std::string quantity = fmt::format("orientation: time until θ is within {}° of the first target (s)", o.within_deg);
  if (!reached_s) quantity += fmt::format(": not within {:.0f} s", tr.t_s.back());
  rows.push_back(comparison_row("orientation_first_target_s", quantity, original, lo, hi, o.source, measured,
                                reached_s && measured >= lo && measured <= hi, name));
}

void compare_line_x(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows) {
  const std::string name = "line";
  const Trajectory tr = read_trajectory(runs_dir + "/" + name);
  for (const LineX& p : ref.line_x.values) {
    if (tr.t_s.back() < p.t_s - 1e-9) continue;  // the run is shorter (--quick)
    const std::size_t i = row_at(tr, p.t_s);
    const double lo = std::min(p.rerun_x_m, p.log_x_m), hi = std::max(p.rerun_x_m, p.log_x_m);
    rows.push_back(comparison_row(fmt::format("line_x_{:.0f}s", p.t_s),
                                  fmt::format("line following: object x at t = {:.1f} s (m)", tr.t_s[i]), p.log_x_m, lo,
                                  hi, ref.line_x.source, tr.x_m[i], tr.x_m[i] >= lo && tr.x_m[i] <= hi, name));
  }
}

void compare_door_angles(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows) {
  std::string loaded;  // the bands of one pushing point follow each other: read each run once
  Trajectory tr;
  for (const DoorAngleBand& b : ref.door_angle.values) {
    const PushingPoint& c = *find_pushing_point(ref.door.pushing_points, b.c);
    const std::string name = door_run(c);
    if (name != loaded) tr = read_trajectory(runs_dir + "/" + name), loaded = name;
    const std::size_t i = row_at(tr, b.t_s);
    const double a = tilt_deg(tr.theta_rad[i]);
    rows.push_back(comparison_row(fmt::format("door_angle_{}s_c{}", b.t_s, point_key(c.c)),
                                  fmt::format("door, C = {}: angle at t = {:.1f} s (°)", c.label, tr.t_s[i]),
                                  b.median_deg, b.min_deg, b.max_deg, ref.door_angle.source, a,
                                  a >= b.min_deg && a <= b.max_deg, name));
  }
}

}  // namespace gs::reports::detail
