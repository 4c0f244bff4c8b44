// SPDX-License-Identifier: MIT
#include "reports/claims.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string_view>

#include "core/error.h"
#include "reports/claim_stats.h"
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

std::string door_noise_run(double c, int seed) { return fmt::format("door_noise_c{}_s{}", point_key(c), seed); }
std::string door_run(const PushingPoint& c) { return fmt::format("door_c{}", point_key(c.c)); }
std::string translation_run(int tilt_deg) { return fmt::format("translation_{}", tilt_key(tilt_deg)); }
std::string rig_door_run(const PushingPoint& c, int seed) {
  return fmt::format("rig_door_c{}_s{}", point_key(c.c), seed);
}
std::string translation_noise_run(int tilt_deg, int seed) {
  return fmt::format("translation_noise_{}_s{}", tilt_key(tilt_deg), seed);
}
std::string task_noise_run(const char* task, int seed) { return fmt::format("{}_noise_s{}", task, seed); }

}  // namespace detail

namespace {

using namespace detail;
namespace st = stats;

/// robots.csv of a measured run: almost never (these runs are measured, not drawn).
constexpr const char* kRobotsRarely = "run.robots_every=6000";

int seeds_of(const ClaimOptions& o) { return claim_seed_count(o); }

/// The seeds 1..n as JSON.
nlohmann::json seed_list(int n) {
  nlohmann::json j = nlohmann::json::array();
  for (int s = 1; s <= n; ++s) j.push_back(s);
  return j;
}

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

/// Every C the noisy door runs cover: the pushing points and the sweep, in increasing order.
std::vector<double> door_cs(const ReferenceValues& ref, const ClaimOptions& o) {
  std::set<double> cs(o.quick ? ref.door.quick_sweep_c.begin() : ref.door.sweep_c.begin(),
                      o.quick ? ref.door.quick_sweep_c.end() : ref.door.sweep_c.end());
  for (const PushingPoint& p : ref.door.pushing_points) cs.insert(p.c);
  return {cs.begin(), cs.end()};
}

/// A label for C: the pushing point's ("5L/8") or "0.35 L".
std::string c_label(const ReferenceValues& ref, double c) {
  const PushingPoint* p = find_pushing_point(ref.door.pushing_points, c);
  return p ? p->label : fmt::format("{} L", c);
}

/// Translation: how many noisy runs per start angle (the seeds spread over the angles, at least
/// two per angle so that each has an interval).
int translation_seeds_per_angle(const ReferenceValues& ref, const ClaimOptions& o) {
  const int n = static_cast<int>(ref.translation.start_tilts_deg.size());
  return std::max(2, (seeds_of(o) + n - 1) / n);
}

// ---- the runs ---------------------------------------------------------------------------------

/// The door with Brownian noise over seeds, at every C of the sweep and every pushing point, for
/// the turning rate and the engaged robots.
void add_door_noise_runs(const ReferenceValues& ref, const ClaimOptions& o, std::vector<ClaimRun>& runs) {
  for (double c : door_cs(ref, o))
    for (int s = 1; s <= seeds_of(o); ++s)
      runs.push_back(make_run(
          door_noise_run(c, s), "door",
          {fmt::format("controller.torque.C={}", c), fmt::format("run.duration_s={}", ref.door.rate_to_s),
           fmt::format("noise.brownian_force_N={}", ref.door.brownian_force_N), fmt::format("run.seed={}", s),
           kRobotsRarely},
          fmt::format("door, C = {}, Brownian noise {} N, seed {}", c_label(ref, c), ref.door.brownian_force_N, s)));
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

std::string translation_theta(int tilt) {
  return fmt::format("object.theta_rad={:.17g}", (90.0 - tilt) * std::numbers::pi / 180.0);
}

/// Translation from each start angle of Fig. 4 without noise (the comparison with the original;
/// the first has the task's video), and with noise over seeds (the claim).
void add_translation_runs(const ReferenceValues& ref, const ClaimOptions& o, std::vector<ClaimRun>& runs) {
  const auto& tilts = ref.translation.start_tilts_deg;
  const std::string duration = fmt::format("run.duration_s={}", ref.translation.duration_s);
  for (int tilt : tilts)
    runs.push_back(make_run(translation_run(tilt), "translation", {translation_theta(tilt), duration},
                            fmt::format("translation, start θ = {}°", tilt), tilt == tilts.front()));
  const int per = translation_seeds_per_angle(ref, o);
  for (std::size_t a = 0; a < tilts.size(); ++a)
    for (int k = 0; k < per; ++k) {
      const int seed = static_cast<int>(a) + 1 + k * static_cast<int>(tilts.size());  // 1, 6, 11, ... for the first
      runs.push_back(make_run(
          translation_noise_run(tilts[a], seed), "translation",
          {translation_theta(tilts[a]), duration, fmt::format("noise.brownian_force_N={}", ref.tasks.brownian_force_N),
           fmt::format("run.seed={}", seed), kRobotsRarely},
          fmt::format("translation, start θ = {}°, Brownian noise {} N, seed {}", tilts[a], ref.tasks.brownian_force_N,
                      seed)));
    }
}

/// The kilobot rig's door (§V) at each trial's C over seeds (heading noise and the random start
/// layout follow the seed), the trial's full length. The robots are saved at 10 Hz for the video
/// run only (the first seed of the point that turns the door).
void add_rig_door_runs(const ReferenceValues& ref, const ClaimOptions& o, std::vector<ClaimRun>& runs) {
  for (const PushingPoint& c : ref.rig_door.pushing_points)
    for (int s = 1; s <= seeds_of(o); ++s) {
      const bool video = c.c == ref.rig_half_turns_door.further_c && s == 1;
      std::vector<std::string> ov = {
          fmt::format("controller.torque.C={}", c.c),
          fmt::format("run.duration_s={}", o.quick ? ref.rig_door.quick_duration_s : ref.rig_door.duration_s),
          fmt::format("run.seed={}", s)};
      if (!video) ov.push_back(kRobotsRarely);
      runs.push_back(make_run(rig_door_run(c, s), "rig-door", std::move(ov),
                              fmt::format("kilobot rig door (simulated), C = {}, seed {}", c.label, s), video));
    }
}

/// One run of each remaining task without noise, each with its video (and the contact sheets'
/// runs); the orientation run also serves the comparison with the original.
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

/// Line following, pose control and Alg. 1 with Brownian noise over seeds (the claims).
void add_task_noise_runs(const ReferenceValues& ref, const ClaimOptions& o, std::vector<ClaimRun>& runs) {
  const auto& t = ref.tasks;
  struct Task {
    const char *run, *preset, *what;
    double duration_s;
  };
  for (const Task& k : {Task{"line", "line", "line following", o.quick ? t.quick_line_s : t.line_s},
                        Task{"pose", "pose", "pose control (Alg. 2)", o.quick ? t.quick_pose_s : t.pose_s},
                        Task{"pose_naive", "pose-naive", "naive pose control (Alg. 1)",
                             o.quick ? t.quick_pose_naive_s : t.pose_naive_s}})
    for (int s = 1; s <= seeds_of(o); ++s) {
      std::vector<std::string> ov = {fmt::format("run.duration_s={}", k.duration_s),
                                     fmt::format("noise.brownian_force_N={}", t.brownian_force_N),
                                     fmt::format("run.seed={}", s), kRobotsRarely};
      // Pose control is judged by its goal held (core/outcome.h): the run ends once that is decided.
      if (std::string_view(k.run) == "pose") ov.push_back("run.stop_when_decided=true");
      runs.push_back(make_run(task_noise_run(k.run, s), k.preset, std::move(ov),
                              fmt::format("{}, Brownian noise {} N, seed {}", k.what, t.brownian_force_N, s)));
    }
}

// ---- the claims -------------------------------------------------------------------------------

/// agree when every verdict agrees, disagree when one disagrees, else inconclusive.
std::string combine(const std::vector<std::string>& verdicts) {
  bool all = true;
  for (const std::string& v : verdicts) {
    if (v == "disagree") return "disagree";
    all = all && v == "agree";
  }
  return all ? "agree" : "inconclusive";
}

nlohmann::json claim_row(const char* id, const ClaimText& text, const std::string& rule, const std::string& measured,
                         nlohmann::json values, nlohmann::json seeds, nlohmann::json runs, const std::string& verdict) {
  return {{"id", id},
          {"section", text.section},
          {"claim", text.claim},
          {"rule", rule},
          {"measured", measured},
          {"values", std::move(values)},
          {"seeds", std::move(seeds)},
          {"runs", std::move(runs)},
          {"verdict", verdict}};
}

/// What the noisy door runs measured, by C (point_key): the turning rate (°/s), the mean engaged
/// robots over the rate window and the fraction of time regathering.
struct DoorNoise {
  std::vector<double> cs;
  std::map<std::string, std::vector<double>> rate, engaged, regather_fraction;
  nlohmann::json runs = nlohmann::json::array();
  int seeds = 0;
};

DoorNoise measure_door_noise(const std::string& runs_dir, const ReferenceValues& ref, const ClaimOptions& o) {
  DoorNoise m;
  m.cs = door_cs(ref, o);
  m.seeds = seeds_of(o);
  const double from = ref.door.rate_from_s, to = ref.door.rate_to_s;
  for (double c : m.cs)
    for (int s = 1; s <= m.seeds; ++s) {
      const std::string name = door_noise_run(c, s), d = runs_dir + "/" + name, key = point_key(c);
      const Trajectory tr = read_trajectory(d);
      read_summary(d);  // present and well-formed
      m.rate[key].push_back(turning_rate(tr, from, to, d));
      m.engaged[key].push_back(mean_over(tr, from, to, [&](std::size_t i) { return tr.n_contact[i]; }));
      m.regather_fraction[key].push_back(
          mean_over(tr, 0, 1e300, [&](std::size_t i) { return tr.regather[i] ? 1.0 : 0.0; }));
      if (find_pushing_point(ref.door.pushing_points, c)) m.runs.push_back(name);
    }
  return m;
}

/// §IV.a (and the original's re-run): the door turns fastest at one point of a set, by the
/// turning rate over seeds.
nlohmann::json claim_fastest(const char* id, const ReferenceValues::FastestTurning& claim, const DoorNoise& m,
                             const ReferenceValues& ref) {
  const double level = ref.statistics.level;
  const std::string best_label = c_label(ref, claim.fastest_c);
  const std::vector<double>& best = m.rate.at(point_key(claim.fastest_c));
  std::string among;
  for (double c : claim.among_c) among += (among.empty() ? "" : ", ") + c_label(ref, c);
  const std::string rule = fmt::format(
      "Agree when the door's turning rate at C = {0} exceeds that at each other point ({1}): every {2:.0f} % Welch "
      "interval of the difference (C = {0} minus the other) lies above 0; disagree when one lies below 0; else "
      "inconclusive.",
      best_label, among, 100 * level);
  std::string measured = fmt::format(
      "Turning rate (least-squares slope of the door angle over {}–{} s), mean [{:.0f} % t interval] over {} seeds "
      "with Brownian noise {} N: ",
      ref.door.rate_from_s, ref.door.rate_to_s, 100 * level, m.seeds, ref.door.brownian_force_N);
  nlohmann::json values = nlohmann::json::object();
  std::vector<std::string> verdicts;
  std::string fastest_by_mean, diffs;
  double best_mean = -1e300;
  for (double c : claim.among_c) {
    const std::vector<double>& rate = m.rate.at(point_key(c));
    const st::Interval i = st::mean_t(rate, level);
    const std::string label = c_label(ref, c);
    values[label] = st::to_json(i, rate);
    measured += fmt::format("C = {}: {} °/s; ", label, st::fmt_interval(i, 2));
    if (i.value > best_mean) best_mean = i.value, fastest_by_mean = label;
    if (c == claim.fastest_c) continue;
    const st::Interval d = st::welch_difference(best, rate, level);
    values["difference_vs_" + label_key(label)] = st::to_json(d, "value");
    verdicts.push_back(st::verdict_above(d, 0));
    diffs += fmt::format("{}C = {}: {}", diffs.empty() ? "" : "; ", label, st::fmt_interval(d, 2));
  }
  measured += fmt::format("fastest by the mean: C = {}. C = {} minus: {} °/s.", fastest_by_mean, best_label, diffs);
  values["fastest_by_mean"] = fastest_by_mean;
  nlohmann::json runs = nlohmann::json::array();
  for (double c : claim.among_c)
    for (int s = 1; s <= m.seeds; ++s) runs.push_back(door_noise_run(c, s));
  return claim_row(id, claim.text, rule, measured, std::move(values), seed_list(m.seeds), std::move(runs),
                   combine(verdicts));
}

/// §IV.a: pushing at the end engages fewer robots than at the compared point.
nlohmann::json claim_end_loses_robots(const DoorNoise& m, const ReferenceValues& ref) {
  const auto& claim = ref.end_loses_robots;
  const double level = ref.statistics.level;
  const PushingPoint& end_pt = *find_pushing_point(ref.door.pushing_points, claim.end_c);
  const PushingPoint& mid_pt = *find_pushing_point(ref.door.pushing_points, claim.compare_c);
  const std::string end_key = point_key(end_pt.c), mid_key = point_key(mid_pt.c);
  const auto &ee = m.engaged.at(end_key), &em = m.engaged.at(mid_key);
  const auto &re = m.regather_fraction.at(end_key), &rm = m.regather_fraction.at(mid_key);
  const st::Interval end = st::mean_t(ee, level), mid = st::mean_t(em, level), d = st::welch_difference(em, ee, level);
  const st::Interval end_r = st::mean_t(re, level), mid_r = st::mean_t(rm, level);
  const std::string rule = fmt::format(
      "Agree when fewer robots touch the door at C = {0} than at C = {1}: the {2:.0f} % Welch interval of C = {1}'s "
      "mean minus C = {0}'s lies above 0; disagree when it lies below 0; else inconclusive.",
      end_pt.label, mid_pt.label, 100 * level);
  const std::string measured = fmt::format(
      "Robots engaged with the door (ρ_i summed, mean over {}–{} s), mean [{:.0f} % t interval] over {} seeds: C = {}: "
      "{}; C = {}: {}; difference {}. Fraction of time regathering: C = {}: {}; C = {}: {}.",
      ref.door.rate_from_s, ref.door.rate_to_s, 100 * level, m.seeds, end_pt.label, st::fmt_interval(end, 1),
      mid_pt.label, st::fmt_interval(mid, 1), st::fmt_interval(d, 1), end_pt.label, st::fmt_interval(end_r, 2),
      mid_pt.label, st::fmt_interval(mid_r, 2));
  const std::string e = "C_" + label_key(end_pt.label), c = "C_" + label_key(mid_pt.label);
  nlohmann::json values = {{"engaged_" + e, st::to_json(end, ee)},
                           {"engaged_" + c, st::to_json(mid, em)},
                           {"difference", st::to_json(d, "value")},
                           {"regather_fraction_" + e, st::to_json(end_r, re)},
                           {"regather_fraction_" + c, st::to_json(mid_r, rm)}};
  nlohmann::json runs = nlohmann::json::array();
  for (double cc : {end_pt.c, mid_pt.c})
    for (int s = 1; s <= m.seeds; ++s) runs.push_back(door_noise_run(cc, s));
  return claim_row("end_loses_robots", claim.text, rule, measured, std::move(values), seed_list(m.seeds),
                   std::move(runs), st::verdict_above(d, 0));
}

/// §IV.c: from every start angle the noisy runs end with |Δθ| below the tolerance.
nlohmann::json claim_dtheta_converges(const std::string& runs_dir, const ReferenceValues& ref, const ClaimOptions& o) {
  const double tolerance = ref.dtheta_converges.final_abs_dtheta_deg, level = ref.statistics.level;
  const auto& tilts = ref.translation.start_tilts_deg;
  const int per = translation_seeds_per_angle(ref, o);
  nlohmann::json values = nlohmann::json::object(), runs = nlohmann::json::array(), seeds = nlohmann::json::array();
  const std::string rule = fmt::format(
      "Agree when for every start angle the {0:.0f} % t interval of the final |Δθ| lies below {1}°; disagree when "
      "for some angle it lies above {1}°; else inconclusive.",
      100 * level, tolerance);
  std::string measured = fmt::format(
      "Final |Δθ|, mean [{:.0f} % t interval] over {} seeds per start angle with Brownian noise {} N (largest |Δθ| "
      "once the object advanced 10 m, mean): ",
      100 * level, per, ref.tasks.brownian_force_N);
  std::vector<std::string> verdicts;
  for (std::size_t a = 0; a < tilts.size(); ++a) {
    std::vector<double> fin, mx;
    for (int k = 0; k < per; ++k) {
      const int seed = static_cast<int>(a) + 1 + k * static_cast<int>(tilts.size());
      const std::string name = translation_noise_run(tilts[a], seed), d = runs_dir + "/" + name,
                        where = d + "/summary.json";
      const nlohmann::json sum = read_summary(d);
      fin.push_back(number_at(sum["outcome"], "final_abs_dtheta_deg", where));
      mx.push_back(number_at(sum["outcome"], "max_abs_dtheta_after_10m_deg", where));
      runs.push_back(name);
      seeds.push_back(seed);
    }
    const st::Interval i = st::mean_t(fin, level), j = st::mean_t(mx, level);
    verdicts.push_back(st::verdict_below(i, tolerance));
    values[fmt::format("{}", tilts[a])] = {{"final_abs_dtheta_deg", st::to_json(i, fin)},
                                           {"max_abs_dtheta_after_10m_deg", st::to_json(j, mx)}};
    measured += fmt::format("{}°: {}° ({:.2f}°); ", tilts[a], st::fmt_interval(i, 2), j.value);
  }
  values["tolerance_deg"] = tolerance;
  measured.resize(measured.size() - 2);
  measured += ".";
  return claim_row("dtheta_converges", ref.dtheta_converges.text, rule, measured, std::move(values), std::move(seeds),
                   std::move(runs), combine(verdicts));
}

/// §IV.d, §IV.e: the noisy runs of a task reach its goal (each summary's outcome, within the
/// run's tolerances) often enough. dist_key: the outcome's final distance, described as `what`.
nlohmann::json claim_goal_reached(const char* id, const ClaimText& text, const std::string& runs_dir, const char* task,
                                  const char* dist_key, const char* what, const ReferenceValues& ref,
                                  const ClaimOptions& o) {
  const double level = ref.statistics.level, min_fraction = ref.statistics.min_reached_fraction;
  const int n = seeds_of(o);
  std::vector<double> reached_s, dist, ang;
  std::size_t reached = 0;
  double tol_m = 0, tol_deg = 0, sim_s = 0;
  nlohmann::json runs = nlohmann::json::array();
  for (int s = 1; s <= n; ++s) {
    const std::string name = task_noise_run(task, s), d = runs_dir + "/" + name, where = d + "/summary.json";
    const nlohmann::json sum = read_summary(d);
    const nlohmann::json& out = sum["outcome"];
    if (bool_at(out, "reached", where)) {
      ++reached;
      if (out.contains("reached_s") && out["reached_s"].is_number()) reached_s.push_back(out["reached_s"]);
    }
    dist.push_back(number_at(out, dist_key, where));
    ang.push_back(number_at(out, "final_angle_error_deg", where));
    tol_m = number_at(out, "tolerance_m", where);
    tol_deg = number_at(out, "tolerance_deg", where);
    sim_s = std::max(sim_s, number_at(sum, "simulated_s", where));
    runs.push_back(name);
  }
  const st::Interval frac = st::wilson(reached, static_cast<std::size_t>(n), level);
  const st::Interval t = st::mean_t(reached_s, level), di = st::mean_t(dist, level), ai = st::mean_t(ang, level);
  const std::string rule = fmt::format(
      "Agree when the {0:.0f} % Wilson interval of the fraction of runs that reached the goal (within {1} m and "
      "{2:.0f}°, each run's outcome) lies above {3}; disagree when it lies below {3}; else inconclusive.",
      100 * level, tol_m, tol_deg, min_fraction);
  const std::string measured = fmt::format(
      "{} of {} runs with Brownian noise {} N reached the goal within {:.0f} s: fraction {} ({:.0f} % Wilson "
      "interval). Time to reach it: {} s (t interval, n = {}); at the end {} {} m, angle error {}°.",
      reached, n, ref.tasks.brownian_force_N, sim_s, st::fmt_interval(frac, 2), 100 * level,
      reached_s.empty() ? std::string("–") : st::fmt_interval(t, 1), reached_s.size(), what, st::fmt_interval(di, 2),
      st::fmt_interval(ai, 1));
  nlohmann::json values = {{"reached", reached},
                           {"runs", n},
                           {"reached_fraction", st::to_json(frac, "value")},
                           {"reached_s", st::to_json(t, reached_s)},
                           {dist_key, st::to_json(di, dist)},
                           {"final_angle_error_deg", st::to_json(ai, ang)},
                           {"simulated_s", sim_s},
                           {"tolerance_m", tol_m},
                           {"tolerance_deg", tol_deg},
                           {"min_reached_fraction", min_fraction}};
  return claim_row(id, text, rule, measured, std::move(values), seed_list(n), std::move(runs),
                   st::verdict_above(frac, min_fraction));
}

/// §IV.e, Figs. 8-9: the noisy runs of pose control hold their goal (core/outcome.h: the centre
/// within hold_rule.axis_m of the goal on each world axis and the axis within angle_deg, for
/// hold_s without a break) often enough. The runs stop once the goal is held (a held run ends
/// hold_s after its time to goal); a run that never holds it failed, and its cause is counted.
nlohmann::json claim_pose_held(const std::string& runs_dir, const ReferenceValues& ref, const ClaimOptions& o) {
  const double level = ref.statistics.level, min_fraction = ref.statistics.min_reached_fraction;
  const int n = seeds_of(o);
  std::vector<double> goal_s, axis_err, ang;
  std::size_t held = 0;
  std::map<std::string, int> causes = {{"wall", 0}, {"split", 0}, {"timeout", 0}};
  double axis_m = 0, angle_deg = 0, hold_s = 0, sim_s = 0;
  nlohmann::json runs = nlohmann::json::array();
  for (int s = 1; s <= n; ++s) {
    const std::string name = task_noise_run("pose", s), d = runs_dir + "/" + name, where = d + "/summary.json";
    const nlohmann::json sum = read_summary(d);
    const nlohmann::json& out = sum["outcome"];
    if (!out.contains("hold_rule") || !out["hold_rule"].is_object())
      throw Error(fmt::format("{}: \"hold_rule\" is missing or not an object", where));
    axis_m = number_at(out["hold_rule"], "axis_m", where);
    angle_deg = number_at(out["hold_rule"], "angle_deg", where);
    hold_s = number_at(out["hold_rule"], "hold_s", where);
    if (bool_at(out, "held", where)) {
      ++held;
      goal_s.push_back(number_at(out, "time_to_goal_s", where));
    } else {
      const auto f = out.find("failure");
      if (f == out.end() || !f->is_string() || !causes.count(f->get<std::string>()))
        throw Error(
            fmt::format("{}: \"failure\" must be \"wall\", \"split\" or \"timeout\" for a run that "
                        "did not hold its goal",
                        where));
      ++causes[f->get<std::string>()];
    }
    axis_err.push_back(
        std::max(std::abs(number_at(out, "final_dx_m", where)), std::abs(number_at(out, "final_dy_m", where))));
    ang.push_back(number_at(out, "final_angle_error_deg", where));
    sim_s = std::max(sim_s, number_at(sum, "simulated_s", where));
    runs.push_back(name);
  }
  const st::Interval frac = st::wilson(held, static_cast<std::size_t>(n), level);
  const st::Interval t = st::mean_t(goal_s, level), ax = st::mean_t(axis_err, level), ai = st::mean_t(ang, level);
  const std::string rule = fmt::format(
      "A run holds its goal when the object's centre stays within {1} m of the goal on each world axis and its axis "
      "within {2:.0f}° of the goal angle for {3:.0f} s without a break (the run stops then). Agree when the {0:.0f} % "
      "Wilson interval of the fraction of runs that held their goal lies above {4}; disagree when it lies below {4}; "
      "else inconclusive.",
      100 * level, axis_m, angle_deg, hold_s, min_fraction);
  const std::string measured = fmt::format(
      "{} of {} runs with Brownian noise {} N held the goal (each at most {:.0f} s): fraction {} ({:.0f} % Wilson "
      "interval). Time to goal (the start of the hold): {} s (t interval, n = {}). Failures: {} against a wall, {} "
      "split, {} timeout. At the end: the larger per-axis position error {} m, angle error {}°.",
      held, n, ref.tasks.brownian_force_N, sim_s, st::fmt_interval(frac, 2), 100 * level,
      goal_s.empty() ? std::string("–") : st::fmt_interval(t, 1), goal_s.size(), causes["wall"], causes["split"],
      causes["timeout"], st::fmt_interval(ax, 2), st::fmt_interval(ai, 1));
  nlohmann::json values = {{"held", held},
                           {"runs", n},
                           {"held_fraction", st::to_json(frac, "value")},
                           {"time_to_goal_s", st::to_json(t, goal_s)},
                           {"final_axis_error_m", st::to_json(ax, axis_err)},
                           {"final_angle_error_deg", st::to_json(ai, ang)},
                           {"failures", causes},
                           {"simulated_s", sim_s},
                           {"hold_rule", {{"axis_m", axis_m}, {"angle_deg", angle_deg}, {"hold_s", hold_s}}},
                           {"min_held_fraction", min_fraction}};
  return claim_row("pose_reached", ref.pose_reached, rule, measured, std::move(values), seed_list(n), std::move(runs),
                   st::verdict_above(frac, min_fraction));
}

/// §IV.e, Fig. 7: over the time both runs of a seed cover, Alg. 2's perpendicular pushes
/// regather less often than Alg. 1's naive ones.
nlohmann::json claim_perpendicular_splits_less(const std::string& runs_dir, const ReferenceValues& ref,
                                               const ClaimOptions& o) {
  const double level = ref.statistics.level;
  const int n = seeds_of(o);
  std::vector<double> frac_naive, frac_perp, var_naive, var_perp, eng_naive, eng_perp;
  nlohmann::json runs = nlohmann::json::array();
  double window_s = 1e300;
  for (int s = 1; s <= n; ++s) {
    const std::string dn = task_noise_run("pose_naive", s), dp = task_noise_run("pose", s);
    const Trajectory naive = read_trajectory(runs_dir + "/" + dn), perp = read_trajectory(runs_dir + "/" + dp);
    const double t_end = std::min(naive.t_s.back(), perp.t_s.back());
    window_s = std::min(window_s, t_end);
    auto regather = [](const Trajectory& tr) { return [&tr](std::size_t i) { return tr.regather[i] ? 1.0 : 0.0; }; };
    frac_naive.push_back(mean_over(naive, 0, t_end, regather(naive)));
    frac_perp.push_back(mean_over(perp, 0, t_end, regather(perp)));
    var_naive.push_back(mean_over(naive, 0, t_end, [&](std::size_t i) { return naive.var_m2[i]; }));
    var_perp.push_back(mean_over(perp, 0, t_end, [&](std::size_t i) { return perp.var_m2[i]; }));
    eng_naive.push_back(mean_over(naive, 0, t_end, [&](std::size_t i) { return naive.n_contact[i]; }));
    eng_perp.push_back(mean_over(perp, 0, t_end, [&](std::size_t i) { return perp.n_contact[i]; }));
    runs.push_back(dn);
    runs.push_back(dp);
  }
  const st::Interval fn = st::mean_t(frac_naive, level), fp = st::mean_t(frac_perp, level),
                     d = st::welch_difference(frac_naive, frac_perp, level);
  const st::Interval vn = st::mean_t(var_naive, level), vp = st::mean_t(var_perp, level);
  const st::Interval en = st::mean_t(eng_naive, level), ep = st::mean_t(eng_perp, level);
  const std::string rule = fmt::format(
      "Agree when the swarm regathers (splits) less with perpendicular pushing: the {:.0f} % Welch interval of the "
      "fraction of time regathering, naive minus perpendicular, lies above 0; disagree when it lies below 0; else "
      "inconclusive.",
      100 * level);
  const std::string measured = fmt::format(
      "Over the first {:.0f} s of {} seeds each with Brownian noise {} N, mean [{:.0f} % t interval]: fraction of "
      "time regathering (variance above the threshold): naive {}, perpendicular {}, difference {}; swarm variance "
      "σ²_x + σ²_y: naive {} m², perpendicular {} m²; engaged robots: naive {}, perpendicular {}.",
      window_s, n, ref.tasks.brownian_force_N, 100 * level, st::fmt_interval(fn, 2), st::fmt_interval(fp, 2),
      st::fmt_interval(d, 2), st::fmt_interval(vn, 1), st::fmt_interval(vp, 1), st::fmt_interval(en, 1),
      st::fmt_interval(ep, 1));
  nlohmann::json values = {{"window_s", window_s},
                           {"regather_fraction_naive", st::to_json(fn, frac_naive)},
                           {"regather_fraction_perpendicular", st::to_json(fp, frac_perp)},
                           {"difference", st::to_json(d, "value")},
                           {"mean_variance_naive_m2", st::to_json(vn, var_naive)},
                           {"mean_variance_perpendicular_m2", st::to_json(vp, var_perp)},
                           {"mean_engaged_naive", st::to_json(en, eng_naive)},
                           {"mean_engaged_perpendicular", st::to_json(ep, eng_perp)}};
  return claim_row("perpendicular_splits_less", ref.perpendicular_splits_less, rule, measured, std::move(values),
                   seed_list(n), std::move(runs), st::verdict_above(d, 0));
}

/// §V: on the simulated rig the door turns further at one point than at the other.
nlohmann::json claim_rig_half_turns_door(const std::string& runs_dir, const ReferenceValues& ref,
                                         const ClaimOptions& o) {
  const auto& claim = ref.rig_half_turns_door;
  const double level = ref.statistics.level;
  const int n = seeds_of(o);
  std::map<std::string, std::vector<double>> turned, engaged;
  nlohmann::json runs = nlohmann::json::array();
  double t_end = 0;
  for (const PushingPoint& c : ref.rig_door.pushing_points)
    for (int s = 1; s <= n; ++s) {
      const std::string name = rig_door_run(c, s), d = runs_dir + "/" + name, key = point_key(c.c);
      const Trajectory tr = read_trajectory(d);
      read_summary(d);
      turned[key].push_back(std::abs(deg(tr.theta_rad.back() - tr.theta_rad.front())));
      engaged[key].push_back(mean_over(tr, 0, 1e300, [&](std::size_t i) { return tr.n_contact[i]; }));
      t_end = tr.t_s.back();
      runs.push_back(name);
    }
  const PushingPoint& far_pt = *find_pushing_point(ref.rig_door.pushing_points, claim.further_c);
  const PushingPoint& near_pt = *find_pushing_point(ref.rig_door.pushing_points, claim.than_c);
  const auto& far = turned[point_key(far_pt.c)];
  const auto& near = turned[point_key(near_pt.c)];
  const auto& far_engaged = engaged[point_key(far_pt.c)];
  const auto& near_engaged = engaged[point_key(near_pt.c)];
  const st::Interval mf = st::mean_t(far, level), mn = st::mean_t(near, level),
                     d = st::welch_difference(far, near, level);
  const st::Interval ef = st::mean_t(far_engaged, level), en = st::mean_t(near_engaged, level);
  const auto [far_min, far_max] = std::minmax_element(far.begin(), far.end());
  const auto [near_min, near_max] = std::minmax_element(near.begin(), near.end());
  const std::string rule = fmt::format(
      "Agree when the door turns further at C = {0} than at C = {1}: the {2:.0f} % Welch interval of the difference "
      "(C = {0} minus C = {1}) lies above 0; disagree when it lies below 0; else inconclusive.",
      far_pt.label, near_pt.label, 100 * level);
  const std::string measured = fmt::format(
      "How far the door turned in {:.0f} s, mean [{:.0f} % t interval] (min–max) over {} seeds each (heading noise and "
      "random start layout): C = {}: {}° ({:.1f}–{:.1f}); C = {}: {}° ({:.1f}–{:.1f}); difference {}°. Robots "
      "touching the door (mean over the run): C = {}: {}; C = {}: {}.",
      t_end, 100 * level, n, far_pt.label, st::fmt_interval(mf, 1), *far_min, *far_max, near_pt.label,
      st::fmt_interval(mn, 1), *near_min, *near_max, st::fmt_interval(d, 1), far_pt.label, st::fmt_interval(ef, 1),
      near_pt.label, st::fmt_interval(en, 1));
  const std::string f = "C_" + label_key(far_pt.label), nn = "C_" + label_key(near_pt.label);
  nlohmann::json values = {{"duration_s", t_end},
                           {"turned_deg_" + f, st::to_json(mf, far)},
                           {"turned_deg_" + nn, st::to_json(mn, near)},
                           {"difference", st::to_json(d, "value")},
                           {"engaged_" + f, st::to_json(ef, far_engaged)},
                           {"engaged_" + nn, st::to_json(en, near_engaged)}};
  return claim_row("rig_half_turns_door", claim.text, rule, measured, std::move(values), seed_list(n), std::move(runs),
                   st::verdict_above(d, 0));
}

/// The door at each pushing point and the C sweep as a band: mean turning rate with its t
/// interval at every C, and the optimum (argmax of the mean) with its bootstrap interval.
nlohmann::json door_section(const DoorNoise& m, const ReferenceValues& ref) {
  const double level = ref.statistics.level;
  nlohmann::json points = nlohmann::json::array();
  for (const PushingPoint& p : ref.door.pushing_points) {
    const std::string key = point_key(p.c);
    points.push_back({{"c", p.c},
                      {"label", p.label},
                      {"rate_deg_per_s", st::to_json(st::mean_t(m.rate.at(key), level), m.rate.at(key))},
                      {"engaged", st::to_json(st::mean_t(m.engaged.at(key), level), m.engaged.at(key))}});
  }
  std::vector<std::vector<double>> groups;
  nlohmann::json mean = nlohmann::json::array(), lo = nlohmann::json::array(), hi = nlohmann::json::array();
  for (double c : m.cs) {
    const std::vector<double>& r = m.rate.at(point_key(c));
    const st::Interval i = st::mean_t(r, level);
    mean.push_back(i.value);
    lo.push_back(i.lo);
    hi.push_back(i.hi);
    groups.push_back(r);
  }
  const st::ArgmaxBootstrap b = st::bootstrap_argmax(
      m.cs, groups, static_cast<std::size_t>(ref.statistics.bootstrap_resamples), ref.statistics.bootstrap_seed, level);
  nlohmann::json sweep = {{"c", m.cs},
                          {"mean", mean},
                          {"lo", lo},
                          {"hi", hi},
                          {"n", m.seeds},
                          {"optimum_c", m.cs[b.best]},
                          {"optimum_lo", b.lo},
                          {"optimum_hi", b.hi},
                          {"optimum_share", b.share},
                          {"resamples", b.resamples},
                          {"bootstrap_seed", ref.statistics.bootstrap_seed}};
  return {{"points", points},
          {"sweep", sweep},
          {"rate_window_s", {ref.door.rate_from_s, ref.door.rate_to_s}},
          {"brownian_force_N", ref.door.brownian_force_N}};
}

nlohmann::json statistics_section(const ReferenceValues& ref, int seeds) {
  const auto& s = ref.statistics;
  return {{"level", s.level},
          {"seeds", seeds},
          {"method",
           fmt::format("{0:.0f} % intervals over seeds: Student's t for a mean (mean ± t(n−1)·sd/√n), Welch's for a "
                       "difference of two means (Welch–Satterthwaite degrees of freedom), Wilson's score interval for "
                       "a fraction of runs, and for the optimum of the C sweep a percentile bootstrap ({1} resamples "
                       "of each C's seeds with replacement, SplitMix64 seed {2}, so the report is reproducible).",
                       100 * s.level, s.bootstrap_resamples, s.bootstrap_seed)},
          {"verdicts",
           "agree: the interval lies on the claim's side of its threshold; disagree: it lies on the other side; "
           "inconclusive: it holds the threshold (more seeds may decide it)."}};
}

}  // namespace

int claim_seed_count(const ClaimOptions& o) {
  const ReferenceValues& ref = reference_values();
  const int n = o.seeds > 0 ? o.seeds : (o.quick ? ref.statistics.quick_seeds : ref.statistics.seeds);
  if (n < 2) throw Error(fmt::format("report: --seeds {} is too few: an interval needs at least 2 seeds", n));
  return n;
}

std::vector<ClaimRun> claim_runs(const ClaimOptions& o) {
  const ReferenceValues& ref = reference_values();
  claim_seed_count(o);
  std::vector<ClaimRun> runs;
  add_door_noise_runs(ref, o, runs);
  add_door_runs(ref, runs);
  add_translation_runs(ref, o, runs);
  add_rig_door_runs(ref, o, runs);
  add_task_runs(o, runs);
  add_task_noise_runs(ref, o, runs);
  return runs;
}

nlohmann::json compute_claims(const std::string& runs_dir, const ClaimOptions& o) {
  const ReferenceValues& ref = reference_values();
  const DoorNoise door = measure_door_noise(runs_dir, ref, o);
  nlohmann::json claims = nlohmann::json::array();
  claims.push_back(claim_fastest("fastest_turning", ref.fastest_turning, door, ref));
  claims.push_back(claim_end_loses_robots(door, ref));
  claims.push_back(claim_dtheta_converges(runs_dir, ref, o));
  claims.push_back(claim_goal_reached("line_reached", ref.line_reached, runs_dir, "line", "final_distance_to_line_m",
                                      "distance to the line", ref, o));
  claims.push_back(claim_pose_held(runs_dir, ref, o));
  claims.push_back(claim_perpendicular_splits_less(runs_dir, ref, o));
  claims.push_back(claim_rig_half_turns_door(runs_dir, ref, o));
  claims.push_back(claim_fastest("original_fastest", ref.original_fastest, door, ref));

  nlohmann::json reference = nlohmann::json::array();
  compare_translation_x(runs_dir, ref, reference);
  compare_orientation_first_target(runs_dir, ref, reference);
  compare_line_x(runs_dir, ref, reference);
  compare_door_angles(runs_dir, ref, reference);
  return {{"quick", o.quick},
          {"seeds", seeds_of(o)},
          {"statistics", statistics_section(ref, seeds_of(o))},
          {"claims", claims},
          {"door", door_section(door, ref)},
          {"reference", reference}};
}

}  // namespace gs::reports
