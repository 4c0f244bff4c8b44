// SPDX-License-Identifier: MIT
#include "reports/claims.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "reports/claims_detail.h"
#include "reports/reference_values.h"
#include "reports/run_readback.h"

namespace gs::reports {

namespace detail {

std::string point_key(double c) { return fmt::format("{}", c); }

std::string label_key(const std::string& label) {
  std::string k = label;
  k.erase(std::remove(k.begin(), k.end(), '/'), k.end());
  return k;
}

std::string tilt_key(int tilt_deg) {
  if (tilt_deg == 0) return "z0";
  return fmt::format("{}{}", tilt_deg > 0 ? 'p' : 'n', std::abs(tilt_deg));
}

std::string door_noise_run(const PushingPoint& c, int seed) {
  return fmt::format("door_noise_c{}_s{}", point_key(c.c), seed);
}
std::string door_run(const PushingPoint& c) { return fmt::format("door_c{}", point_key(c.c)); }
std::string translation_run(int tilt_deg) { return fmt::format("translation_{}", tilt_key(tilt_deg)); }
std::string rig_door_run(const PushingPoint& c, int seed) {
  return fmt::format("rig_door_c{}_s{}", point_key(c.c), seed);
}

}  // namespace detail

namespace {

using namespace detail;

int noisy_seed_count(const ClaimOptions& o) { return o.quick ? 2 : 6; }
int rig_seed_count(const ClaimOptions& o) { return o.quick ? 2 : 4; }

ClaimRun make_run(std::string name, const std::string& preset, std::vector<std::string> overrides, std::string summary,
                  bool video = false) {
  ClaimRun r;
  r.name = std::move(name);
  r.scenario = load_scenario(preset, overrides);
  r.overrides = std::move(overrides);
  r.summary = std::move(summary);
  r.video = video;
  return r;
}

// ---- the runs ---------------------------------------------------------------------------------

/// The door with Brownian noise over seeds, for the turning rate and the engaged robots of each C.
/// Robots are saved rarely: these runs are measured, not drawn.
void add_door_noise_runs(const ReferenceValues& ref, const ClaimOptions& o, std::vector<ClaimRun>& runs) {
  for (const PushingPoint& c : ref.door.pushing_points)
    for (int s = 1; s <= noisy_seed_count(o); ++s)
      runs.push_back(
          make_run(door_noise_run(c, s), "door",
                   {fmt::format("controller.torque.C={}", c.c), fmt::format("run.duration_s={}", ref.door.rate_to_s),
                    fmt::format("noise.brownian_force_N={}", ref.door.brownian_force_N), fmt::format("run.seed={}", s),
                    "run.robots_every=600"},
                   fmt::format("door, C = {}, Brownian noise {} N, seed {}", c.label, ref.door.brownian_force_N, s)));
}

/// The door without noise, as the original simulations were re-run: long enough for the last
/// door angle they are compared at. The fastest point's run has the task's video.
void add_door_runs(const ReferenceValues& ref, std::vector<ClaimRun>& runs) {
  double until_s = 0;
  for (const DoorAngleBand& b : ref.door_angle.values) until_s = std::max(until_s, b.t_s);
  for (const PushingPoint& c : ref.door.pushing_points)
    runs.push_back(make_run(door_run(c), "door",
                            {fmt::format("controller.torque.C={}", c.c), fmt::format("run.duration_s={}", until_s)},
                            fmt::format("door, C = {}, no noise", c.label), c.c == ref.fastest_turning.fastest_c));
}

/// Translation from each start angle of Fig. 4; the first has the task's video.
void add_translation_runs(const ReferenceValues& ref, std::vector<ClaimRun>& runs) {
  const auto& tilts = ref.translation.start_tilts_deg;
  for (int tilt : tilts) {
    const double theta = (90.0 - tilt) * std::numbers::pi / 180.0;
    runs.push_back(make_run(translation_run(tilt), "translation",
                            {fmt::format("object.theta_rad={:.17g}", theta), "run.duration_s=25"},
                            fmt::format("translation, start θ = {}°", tilt), tilt == tilts.front()));
  }
}

/// The kilobot rig's door (§V) at each trial's C over seeds, the trial's full length. The robots
/// are saved at 10 Hz for the video run only (the first seed of the point that turns the door).
void add_rig_door_runs(const ReferenceValues& ref, const ClaimOptions& o, std::vector<ClaimRun>& runs) {
  for (const PushingPoint& c : ref.rig_door.pushing_points)
    for (int s = 1; s <= rig_seed_count(o); ++s) {
      const bool video = c.c == ref.rig_half_turns_door.further_c && s == 1;
      std::vector<std::string> ov = {fmt::format("controller.torque.C={}", c.c),
                                     fmt::format("run.duration_s={}", ref.rig_door.duration_s),
                                     fmt::format("run.seed={}", s)};
      if (!video) ov.push_back("run.robots_every=1500");
      runs.push_back(make_run(rig_door_run(c, s), "rig-door", std::move(ov),
                              fmt::format("kilobot rig door (simulated), C = {}, seed {}", c.label, s), video));
    }
}

/// One run of each remaining task, each with its video. The orientation run serves the
/// comparison and its video (Fig. 3's claims are covered by the figure).
void add_task_runs(const ClaimOptions& o, std::vector<ClaimRun>& runs) {
  runs.push_back(make_run("orientation", "orientation", {o.quick ? "run.duration_s=12" : "run.duration_s=40"},
                          "orientation, first targets", true));
  runs.push_back(
      make_run("line", "line", {o.quick ? "run.duration_s=40" : "run.duration_s=100"}, "line following", true));
  runs.push_back(make_run("pose-naive", "pose-naive", {o.quick ? "run.duration_s=40" : "run.duration_s=120"},
                          "naive pose control (Alg. 1)", true));
  runs.push_back(
      make_run("pose", "pose", {o.quick ? "run.duration_s=40" : "run.duration_s=300"}, "pose control (Alg. 2)", true));
}

// ---- the claims -------------------------------------------------------------------------------

const char* verdict(bool agree) { return agree ? "agree" : "disagree"; }

nlohmann::json claim_row(const char* id, const ClaimText& text, const std::string& measured, nlohmann::json values,
                         nlohmann::json seeds, nlohmann::json runs, bool agree) {
  return {{"id", id},
          {"section", text.section},
          {"claim", text.claim},
          {"measured", measured},
          {"values", std::move(values)},
          {"seeds", std::move(seeds)},
          {"runs", std::move(runs)},
          {"verdict", verdict(agree)}};
}

/// What the noisy door runs measured, by pushing point (point_key): the turning rate (°/s), the
/// mean engaged robots over the rate window and the fraction of time regathering.
struct DoorNoise {
  std::map<std::string, std::vector<double>> rate, engaged, regather_fraction;
  nlohmann::json runs = nlohmann::json::array(), seeds = nlohmann::json::array();
};

DoorNoise measure_door_noise(const std::string& runs_dir, const ReferenceValues& ref, const ClaimOptions& o) {
  DoorNoise m;
  const double from = ref.door.rate_from_s, to = ref.door.rate_to_s;
  for (const PushingPoint& c : ref.door.pushing_points)
    for (int s = 1; s <= noisy_seed_count(o); ++s) {
      const std::string name = door_noise_run(c, s), d = runs_dir + "/" + name, key = point_key(c.c);
      const Trajectory tr = read_trajectory(d);
      const nlohmann::json sum = read_summary(d);
      m.rate[key].push_back(turning_rate(tr, from, to, d));
      m.engaged[key].push_back(mean_over(tr, from, to, [&](std::size_t i) { return tr.n_contact[i]; }));
      m.regather_fraction[key].push_back(
          mean_over(tr, 0, 1e300, [&](std::size_t i) { return tr.regather[i] ? 1.0 : 0.0; }));
      m.runs.push_back(name);
      if (c.c == ref.fastest_turning.fastest_c) m.seeds.push_back(sum.value("seed", 0ULL));
    }
  return m;
}

/// §IV.a: the door turns fastest at the paper's point, by the mean turning rate over seeds.
nlohmann::json claim_fastest_turning(const DoorNoise& m, const ReferenceValues& ref, const ClaimOptions& o) {
  nlohmann::json values = nlohmann::json::object();
  std::string measured = fmt::format(
      "Turning rate (least-squares slope of the door angle over {}–{} s), mean ± sd over {} seeds with Brownian "
      "noise {} N: ",
      ref.door.rate_from_s, ref.door.rate_to_s, noisy_seed_count(o), ref.door.brownian_force_N);
  std::string best;
  double best_rate = -1e300;
  for (const PushingPoint& c : ref.door.pushing_points) {
    const std::vector<double>& rate = m.rate.at(point_key(c.c));
    const MeanSd ms = mean_sd(rate);
    values[c.label] = json_ms(ms, rate);
    measured += fmt::format("C = {}: {} °/s; ", c.label, fmt_ms(ms, 2));
    if (ms.mean > best_rate) best_rate = ms.mean, best = c.label;
  }
  measured += fmt::format("fastest: C = {}.", best);
  values["fastest"] = best;
  const std::string& expected = find_pushing_point(ref.door.pushing_points, ref.fastest_turning.fastest_c)->label;
  return claim_row("fastest_turning", ref.fastest_turning.text, measured, std::move(values), m.seeds, m.runs,
                   best == expected);
}

/// §IV.a: pushing at the end engages fewer robots than at the compared point.
nlohmann::json claim_end_loses_robots(const DoorNoise& m, const ReferenceValues& ref, const ClaimOptions& o) {
  const auto& claim = ref.end_loses_robots;
  const PushingPoint& end_pt = *find_pushing_point(ref.door.pushing_points, claim.end_c);
  const PushingPoint& mid_pt = *find_pushing_point(ref.door.pushing_points, claim.compare_c);
  const std::string end_key = point_key(end_pt.c), mid_key = point_key(mid_pt.c);
  const MeanSd end = mean_sd(m.engaged.at(end_key)), mid = mean_sd(m.engaged.at(mid_key));
  const MeanSd end_r = mean_sd(m.regather_fraction.at(end_key)), mid_r = mean_sd(m.regather_fraction.at(mid_key));
  const std::string measured = fmt::format(
      "Robots engaged with the door (ρ_i summed, mean over {}–{} s), mean ± sd over {} seeds: C = {}: {}; C = {}: "
      "{}. Fraction of time regathering: C = {}: {}; C = {}: {}.",
      ref.door.rate_from_s, ref.door.rate_to_s, noisy_seed_count(o), end_pt.label, fmt_ms(end, 1), mid_pt.label,
      fmt_ms(mid, 1), end_pt.label, fmt_ms(end_r, 2), mid_pt.label, fmt_ms(mid_r, 2));
  const std::string e = "C_" + label_key(end_pt.label), c = "C_" + label_key(mid_pt.label);
  nlohmann::json values = {{"engaged_" + e, json_ms(end, m.engaged.at(end_key))},
                           {"engaged_" + c, json_ms(mid, m.engaged.at(mid_key))},
                           {"regather_fraction_" + e, json_ms(end_r, m.regather_fraction.at(end_key))},
                           {"regather_fraction_" + c, json_ms(mid_r, m.regather_fraction.at(mid_key))}};
  return claim_row("end_loses_robots", claim.text, measured, std::move(values), m.seeds, m.runs, end.mean < mid.mean);
}

/// §IV.c: every translation run ends with |Δθ| below the tolerance.
nlohmann::json claim_dtheta_converges(const std::string& runs_dir, const ReferenceValues& ref) {
  const double tolerance = ref.dtheta_converges.final_abs_dtheta_deg;
  nlohmann::json values = nlohmann::json::object(), runs = nlohmann::json::array(), seeds = nlohmann::json::array();
  std::string measured = "Final |Δθ| (and the largest |Δθ| once the object advanced 10 m) for each start angle: ";
  bool all = true;
  for (int tilt : ref.translation.start_tilts_deg) {
    const std::string name = translation_run(tilt), d = runs_dir + "/" + name, where = d + "/summary.json";
    const nlohmann::json sum = read_summary(d);
    const nlohmann::json& out = sum["outcome"];
    const double fin = number_at(out, "final_abs_dtheta_deg", where);
    const double mx = number_at(out, "max_abs_dtheta_after_10m_deg", where);
    all = all && fin < tolerance;
    values[fmt::format("{}", tilt)] = {{"final_abs_dtheta_deg", fin}, {"max_abs_dtheta_after_10m_deg", mx}};
    measured += fmt::format("{}°: {:.2f}° ({:.2f}°); ", tilt, fin, mx);
    runs.push_back(name);
    seeds.push_back(sum.value("seed", 0ULL));
  }
  values["tolerance_deg"] = tolerance;
  measured += fmt::format("all below {}°: {}.", tolerance, all ? "yes" : "no");
  return claim_row("dtheta_converges", ref.dtheta_converges.text, measured, std::move(values), std::move(seeds),
                   std::move(runs), all);
}

/// §IV.d, §IV.e: a task run reached its goal (its summary's outcome, within the run's tolerances).
/// dist_key: the outcome's final distance, described as `what`.
nlohmann::json claim_goal_reached(const char* id, const ClaimText& text, const std::string& runs_dir,
                                  const std::string& name, const char* dist_key, const char* what) {
  const std::string d = runs_dir + "/" + name, where = d + "/summary.json";
  const nlohmann::json sum = read_summary(d);
  const nlohmann::json& out = sum["outcome"];
  const bool reached = bool_at(out, "reached", where);
  const double dist = number_at(out, dist_key, where), ang = number_at(out, "final_angle_error_deg", where);
  const double tol_m = number_at(out, "tolerance_m", where), tol_deg = number_at(out, "tolerance_deg", where);
  const double sim_s = number_at(sum, "simulated_s", where);
  std::string measured = reached
                             ? fmt::format("Reached (within {} m and {:.0f}°) at t = {:.1f} s", tol_m, tol_deg,
                                           out["reached_s"].is_number() ? out["reached_s"].get<double>() : -1.0)
                             : fmt::format("Not reached within {} m and {:.0f}° in {:.0f} s", tol_m, tol_deg, sim_s);
  measured +=
      fmt::format("; at the end {} {:.2f} m, angle error {:.1f}° (seed {}).", what, dist, ang, sum.value("seed", 0ULL));
  nlohmann::json values = {{"reached", reached},   {dist_key, dist},       {"final_angle_error_deg", ang},
                           {"simulated_s", sim_s}, {"tolerance_m", tol_m}, {"tolerance_deg", tol_deg}};
  return claim_row(id, text, measured, std::move(values), nlohmann::json::array({sum.value("seed", 0ULL)}),
                   nlohmann::json::array({name}), reached);
}

/// §IV.e, Fig. 7: over the time both runs cover, Alg. 2's perpendicular pushes regather less
/// often than Alg. 1's naive ones.
nlohmann::json claim_perpendicular_splits_less(const std::string& runs_dir, const ReferenceValues& ref) {
  const Trajectory naive = read_trajectory(runs_dir + "/pose-naive"), perp = read_trajectory(runs_dir + "/pose");
  const nlohmann::json sn = read_summary(runs_dir + "/pose-naive"), sp = read_summary(runs_dir + "/pose");
  const double t_end = std::min(naive.t_s.back(), perp.t_s.back());
  auto stats = [&](const Trajectory& tr) {
    return std::array<double, 3>{mean_over(tr, 0, t_end, [&](std::size_t i) { return tr.regather[i] ? 1.0 : 0.0; }),
                                 mean_over(tr, 0, t_end, [&](std::size_t i) { return tr.var_m2[i]; }),
                                 mean_over(tr, 0, t_end, [&](std::size_t i) { return tr.n_contact[i]; })};
  };
  const auto a = stats(naive), b = stats(perp);
  const std::string measured = fmt::format(
      "Over the first {:.0f} s: fraction of time regathering (the swarm split, variance above the threshold): naive "
      "{:.2f}, perpendicular {:.2f}; mean swarm variance σ²_x + σ²_y: naive {:.1f} m², perpendicular {:.1f} m²; "
      "mean engaged robots: naive {:.1f}, perpendicular {:.1f} (seeds {} and {}). Verdict by the fraction of time "
      "regathering.",
      t_end, a[0], b[0], a[1], b[1], a[2], b[2], sn.value("seed", 0ULL), sp.value("seed", 0ULL));
  nlohmann::json values = {{"window_s", t_end},
                           {"regather_fraction_naive", a[0]},
                           {"regather_fraction_perpendicular", b[0]},
                           {"mean_variance_naive_m2", a[1]},
                           {"mean_variance_perpendicular_m2", b[1]},
                           {"mean_engaged_naive", a[2]},
                           {"mean_engaged_perpendicular", b[2]}};
  return claim_row("perpendicular_splits_less", ref.perpendicular_splits_less, measured, std::move(values),
                   nlohmann::json::array({sn.value("seed", 0ULL), sp.value("seed", 0ULL)}),
                   nlohmann::json::array({"pose-naive", "pose"}), b[0] < a[0]);
}

/// §V: on the simulated rig, every trial at one point turned the door further than every trial
/// at the other.
nlohmann::json claim_rig_half_turns_door(const std::string& runs_dir, const ReferenceValues& ref,
                                         const ClaimOptions& o) {
  const auto& claim = ref.rig_half_turns_door;
  std::map<std::string, std::vector<double>> turned, engaged;
  nlohmann::json runs = nlohmann::json::array(), seeds = nlohmann::json::array();
  double t_end = 0;
  for (const PushingPoint& c : ref.rig_door.pushing_points)
    for (int s = 1; s <= rig_seed_count(o); ++s) {
      const std::string name = rig_door_run(c, s), d = runs_dir + "/" + name, key = point_key(c.c);
      const Trajectory tr = read_trajectory(d);
      const nlohmann::json sum = read_summary(d);
      turned[key].push_back(std::abs(deg(tr.theta_rad.back() - tr.theta_rad.front())));
      engaged[key].push_back(mean_over(tr, 0, 1e300, [&](std::size_t i) { return tr.n_contact[i]; }));
      t_end = tr.t_s.back();
      runs.push_back(name);
      if (c.c == claim.further_c) seeds.push_back(sum.value("seed", 0ULL));
    }
  const PushingPoint& far_pt = *find_pushing_point(ref.rig_door.pushing_points, claim.further_c);
  const PushingPoint& near_pt = *find_pushing_point(ref.rig_door.pushing_points, claim.than_c);
  const auto& far = turned[point_key(far_pt.c)];
  const auto& near = turned[point_key(near_pt.c)];
  const auto& far_engaged = engaged[point_key(far_pt.c)];
  const auto& near_engaged = engaged[point_key(near_pt.c)];
  const MeanSd mf = mean_sd(far), mn = mean_sd(near), ef = mean_sd(far_engaged), en = mean_sd(near_engaged);
  const auto [far_min, far_max] = std::minmax_element(far.begin(), far.end());
  const auto [near_min, near_max] = std::minmax_element(near.begin(), near.end());
  const bool agree = *far_min > *near_max;
  std::string seed_list;
  for (const auto& x : seeds)
    seed_list += (seed_list.empty() ? "" : ", ") + std::to_string(x.get<unsigned long long>());
  const std::string measured = fmt::format(
      "How far the door turned in {:.0f} s, mean ± sd [min, max] over {} seeds ({}) each: C = {}: {}° [{:.1f}, "
      "{:.1f}]; C = {}: {}° [{:.1f}, {:.1f}]. Robots touching the door (mean over the run): C = {}: {}; C = {}: {}. "
      "Verdict: agree when every C = {} trial turned the door further than every C = {} trial.",
      t_end, far.size(), seed_list, far_pt.label, fmt_ms(mf, 1), *far_min, *far_max, near_pt.label, fmt_ms(mn, 1),
      *near_min, *near_max, far_pt.label, fmt_ms(ef, 1), near_pt.label, fmt_ms(en, 1), far_pt.label, near_pt.label);
  const std::string f = "C_" + label_key(far_pt.label), n = "C_" + label_key(near_pt.label);
  nlohmann::json values = {{"duration_s", t_end},
                           {"turned_deg_" + f, json_ms(mf, far)},
                           {"turned_deg_" + n, json_ms(mn, near)},
                           {"engaged_" + f, json_ms(ef, far_engaged)},
                           {"engaged_" + n, json_ms(en, near_engaged)}};
  return claim_row("rig_half_turns_door", claim.text, measured, std::move(values), std::move(seeds), std::move(runs),
                   agree);
}

}  // namespace

std::vector<ClaimRun> claim_runs(const ClaimOptions& o) {
  const ReferenceValues& ref = reference_values();
  std::vector<ClaimRun> runs;
  add_door_noise_runs(ref, o, runs);
  add_door_runs(ref, runs);
  add_translation_runs(ref, runs);
  add_rig_door_runs(ref, o, runs);
  add_task_runs(o, runs);
  return runs;
}

nlohmann::json compute_claims(const std::string& runs_dir, const ClaimOptions& o) {
  const ReferenceValues& ref = reference_values();
  const DoorNoise door = measure_door_noise(runs_dir, ref, o);
  nlohmann::json claims = nlohmann::json::array();
  claims.push_back(claim_fastest_turning(door, ref, o));
  claims.push_back(claim_end_loses_robots(door, ref, o));
  claims.push_back(claim_dtheta_converges(runs_dir, ref));
  claims.push_back(claim_goal_reached("line_reached", ref.line_reached, runs_dir, "line", "final_distance_to_line_m",
                                      "distance to the line"));
  claims.push_back(claim_goal_reached("pose_reached", ref.pose_reached, runs_dir, "pose", "final_position_error_m",
                                      "distance to the goal"));
  claims.push_back(claim_perpendicular_splits_less(runs_dir, ref));
  claims.push_back(claim_rig_half_turns_door(runs_dir, ref, o));

  nlohmann::json reference = nlohmann::json::array();
  compare_translation_x(runs_dir, ref, reference);
  compare_orientation_first_target(runs_dir, ref, reference);
  compare_line_x(runs_dir, ref, reference);
  compare_door_angles(runs_dir, ref, reference);
  return {{"quick", o.quick}, {"claims", claims}, {"reference", reference}};
}

}  // namespace gs::reports
