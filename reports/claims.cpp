// SPDX-License-Identifier: MIT
#include "reports/claims.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"

namespace gs::reports {

namespace {

constexpr double kPi = 3.14159265358979323846;
double deg(double rad) { return rad * 180.0 / kPi; }

// The paper's four pushing points for Fig. 2, as fractions of the door length L.
struct CValue {
  double c;
  const char* label;
  const char* key;
};
constexpr CValue kDoorC[] = {{0.5, "L/2", "0.5"}, {0.625, "5L/8", "0.625"}, {0.75, "3L/4", "0.75"}, {1.0, "L", "1"}};

// Fig. 4's start angles (the paper's θ, tilt from vertical) and the object angle from +x.
struct StartAngle {
  int tilt_deg;
  const char* key;
};
constexpr StartAngle kStarts[] = {{30, "p30"}, {15, "p15"}, {0, "z0"}, {-15, "n15"}, {-30, "n30"}};

// Claim windows and tolerances (the README's test tolerances; c_sweep's window).
constexpr double kRateFrom_s = 1.5, kRateTo_s = 7.0;
constexpr double kDthetaTolerance_deg = 4.0;
constexpr double kBrownian_N = 20.0;

int noisy_seed_count(const ClaimOptions& o) { return o.quick ? 2 : 6; }

// The §V hardware trial on the simulated kilobot rig (rig-door): C = L and C = L/2 over seeds,
// the trials' full 150 s also in quick mode (at 60 s the order of the two is still reversed).
struct RigC {
  double c;
  const char* label;
  const char* key;
};
constexpr RigC kRigC[] = {{1.0, "L", "1"}, {0.5, "L/2", "0.5"}};
constexpr double kRigDuration_s = 150.0;
int rig_seed_count(const ClaimOptions& o) { return o.quick ? 2 : 4; }
std::string rig_name(const RigC& c, int seed) { return fmt::format("rig_door_c{}_s{}", c.key, seed); }

std::string door_noise_name(const CValue& c, int seed) { return fmt::format("door_noise_c{}_s{}", c.key, seed); }
std::string door_name(const CValue& c) { return fmt::format("door_c{}", c.key); }
std::string translation_name(const StartAngle& a) { return fmt::format("translation_{}", a.key); }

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

// ---- reading a run back ----------------------------------------------------------------------

struct Trajectory {
  std::vector<double> t_s, x_m, theta_rad, n_contact, var_m2;
  std::vector<double> target_theta_rad;  ///< NaN where the task has no target angle
  std::vector<bool> regather;
};

Trajectory read_trajectory(const std::string& dir) {
  CsvReader csv(dir + "/trajectory.csv");
  const int t = csv.require("t_s"), mode = csv.require("mode"), x = csv.require("object_x_m"),
            th = csv.require("object_theta_rad"), nc = csv.require("n_contact"), vx = csv.require("var_x_m2"),
            vy = csv.require("var_y_m2"), tg = csv.require("target_theta_rad");
  Trajectory tr;
  while (csv.next()) {
    tr.target_theta_rad.push_back(csv.optional_number(tg).value_or(std::numeric_limits<double>::quiet_NaN()));
    tr.t_s.push_back(csv.number(t));
    tr.x_m.push_back(csv.number(x));
    tr.theta_rad.push_back(csv.number(th));
    tr.n_contact.push_back(csv.number(nc));
    tr.var_m2.push_back(csv.number(vx) + csv.number(vy));
    tr.regather.push_back(csv.cell(mode) == "regather");
  }
  if (tr.t_s.size() < 2) throw Error(fmt::format("{}/trajectory.csv: fewer than two rows", dir));
  return tr;
}

nlohmann::json read_summary(const std::string& dir) {
  const std::string path = dir + "/summary.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: {}", path, e.what()));
  }
  if (!j.is_object() || !j.contains("outcome") || !j["outcome"].is_object())
    throw Error(fmt::format("{}: no \"outcome\" object", path));
  return j;
}

double number_at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number())
    throw Error(fmt::format("{}: \"{}\" is missing or not a number", where, key));
  return j[key].get<double>();
}

bool bool_at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_boolean())
    throw Error(fmt::format("{}: \"{}\" is missing or not true/false", where, key));
  return j[key].get<bool>();
}

double tilt_deg(double theta_rad) { return 90.0 - deg(theta_rad); }

/// Index of the row nearest in time to t_s.
std::size_t row_at(const Trajectory& tr, double t_s) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < tr.t_s.size(); ++i)
    if (std::abs(tr.t_s[i] - t_s) < std::abs(tr.t_s[best] - t_s)) best = i;
  return best;
}

/// Least-squares slope of the door angle (°/s) over [from, to].
double turning_rate(const Trajectory& tr, double from, double to, const std::string& dir) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < tr.t_s.size(); ++i) {
    if (tr.t_s[i] < from || tr.t_s[i] > to) continue;
    const double y = tilt_deg(tr.theta_rad[i]);
    n += 1;
    st += tr.t_s[i];
    sy += y;
    stt += tr.t_s[i] * tr.t_s[i];
    sty += tr.t_s[i] * y;
  }
  const double den = n * stt - st * st;
  if (n < 2 || den <= 0) throw Error(fmt::format("{}/trajectory.csv: no rows between {} s and {} s", dir, from, to));
  return (n * sty - st * sy) / den;
}

template <class F>
double mean_over(const Trajectory& tr, double from, double to, F value) {
  double s = 0;
  long n = 0;
  for (std::size_t i = 0; i < tr.t_s.size(); ++i)
    if (tr.t_s[i] >= from && tr.t_s[i] <= to) {
      s += value(i);
      ++n;
    }
  return n > 0 ? s / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

struct MeanSd {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd m;
  m.n = v.size();
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(std::max<std::size_t>(1, v.size()));
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return m;
}
std::string fmt_ms(const MeanSd& m, int digits) {
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.sd, digits);
}
nlohmann::json json_ms(const MeanSd& m, const std::vector<double>& v) {
  return {{"mean", m.mean}, {"sd", m.sd}, {"n", m.n}, {"samples", v}};
}

const char* verdict(bool agree) { return agree ? "agree" : "disagree"; }

}  // namespace

std::vector<ClaimRun> claim_runs(const ClaimOptions& o) {
  std::vector<ClaimRun> runs;
  // Door with Brownian noise over seeds: turning rate and engaged robots for each C. Robots are
  // saved rarely: these runs are measured, not drawn.
  for (const CValue& c : kDoorC)
    for (int s = 1; s <= noisy_seed_count(o); ++s)
      runs.push_back(make_run(door_noise_name(c, s), "door",
                              {fmt::format("controller.torque.C={}", c.c), fmt::format("run.duration_s={}", kRateTo_s),
                               fmt::format("noise.brownian_force_N={}", kBrownian_N), fmt::format("run.seed={}", s),
                               "run.robots_every=600"},
                              fmt::format("door, C = {}, Brownian noise {} N, seed {}", c.label, kBrownian_N, s)));
  // Door without noise, as the reference re-ran the original (§7.2): angles at 5 s and 10 s.
  for (const CValue& c : kDoorC)
    runs.push_back(make_run(door_name(c), "door", {fmt::format("controller.torque.C={}", c.c), "run.duration_s=10"},
                            fmt::format("door, C = {}, no noise", c.label), c.c == 0.625));
  // Translation from the five start angles of Fig. 4 (reference §7.3 compares x at 20 s).
  for (const StartAngle& a : kStarts) {
    const double theta = (90.0 - a.tilt_deg) * kPi / 180.0;
    runs.push_back(make_run(translation_name(a), "translation",
                            {fmt::format("object.theta_rad={:.17g}", theta), "run.duration_s=25"},
                            fmt::format("translation, start θ = {}°", a.tilt_deg), a.tilt_deg == 30));
  }
  // The kilobot rig's door (§V): how far the door turns in 150 s at C = L and at C = L/2. The
  // robots are saved at 10 Hz for the video run only.
  for (const RigC& c : kRigC)
    for (int s = 1; s <= rig_seed_count(o); ++s) {
      const bool video = c.c == 0.5 && s == 1;
      std::vector<std::string> ov = {fmt::format("controller.torque.C={}", c.c),
                                     fmt::format("run.duration_s={}", kRigDuration_s), fmt::format("run.seed={}", s)};
      if (!video) ov.push_back("run.robots_every=1500");
      runs.push_back(make_run(rig_name(c, s), "rig-door", std::move(ov),
                              fmt::format("kilobot rig door (simulated), C = {}, seed {}", c.label, s), video));
    }
  // Orientation: only for its video (the claims of Fig. 3 are covered by the figure).
  runs.push_back(make_run("orientation", "orientation", {o.quick ? "run.duration_s=12" : "run.duration_s=40"},
                          "orientation, first targets", true));
  runs.push_back(
      make_run("line", "line", {o.quick ? "run.duration_s=40" : "run.duration_s=100"}, "line following", true));
  runs.push_back(make_run("pose-naive", "pose-naive", {o.quick ? "run.duration_s=40" : "run.duration_s=120"},
                          "naive pose control (Alg. 1)", true));
  runs.push_back(
      make_run("pose", "pose", {o.quick ? "run.duration_s=40" : "run.duration_s=300"}, "pose control (Alg. 2)", true));
  return runs;
}

nlohmann::json compute_claims(const std::string& runs_dir, const ClaimOptions& o) {
  auto dir = [&](const std::string& name) { return runs_dir + "/" + name; };
  nlohmann::json claims = nlohmann::json::array();
  nlohmann::json reference = nlohmann::json::array();

  // ---- door over noisy seeds ----
  std::map<std::string, std::vector<double>> rate, engaged, regather_frac;
  nlohmann::json door_runs = nlohmann::json::array(), seeds = nlohmann::json::array();
  for (const CValue& c : kDoorC)
    for (int s = 1; s <= noisy_seed_count(o); ++s) {
      const std::string name = door_noise_name(c, s), d = dir(name);
      const Trajectory tr = read_trajectory(d);
      const nlohmann::json sum = read_summary(d);
      rate[c.key].push_back(turning_rate(tr, kRateFrom_s, kRateTo_s, d));
      engaged[c.key].push_back(mean_over(tr, kRateFrom_s, kRateTo_s, [&](std::size_t i) { return tr.n_contact[i]; }));
      regather_frac[c.key].push_back(
          mean_over(tr, 0, 1e300, [&](std::size_t i) { return tr.regather[i] ? 1.0 : 0.0; }));
      door_runs.push_back(name);
      if (c.c == 0.625) seeds.push_back(sum.value("seed", 0ULL));
    }
  {
    nlohmann::json values = nlohmann::json::object();
    std::string measured = fmt::format(
        "Turning rate (least-squares slope of the door angle over {}–{} s), mean ± sd over {} seeds with Brownian "
        "noise {} N: ",
        kRateFrom_s, kRateTo_s, noisy_seed_count(o), kBrownian_N);
    std::string best;
    double best_rate = -1e300;
    for (const CValue& c : kDoorC) {
      const MeanSd m = mean_sd(rate[c.key]);
      values[c.label] = json_ms(m, rate[c.key]);
      measured += fmt::format("C = {}: {} °/s; ", c.label, fmt_ms(m, 2));
      if (m.mean > best_rate) best_rate = m.mean, best = c.label;
    }
    measured += fmt::format("fastest: C = {}.", best);
    values["fastest"] = best;
    claims.push_back({{"id", "fastest_turning"},
                      {"section", "§IV.a, Fig. 2"},
                      {"claim", "The door turns fastest when the swarm pushes at C = 5L/8 (of L/2, 5L/8, 3L/4 and L)."},
                      {"measured", measured},
                      {"values", values},
                      {"seeds", seeds},
                      {"runs", door_runs},
                      {"verdict", verdict(best == "5L/8")}});
  }
  {
    const MeanSd end = mean_sd(engaged["1"]), mid = mean_sd(engaged["0.625"]);
    const MeanSd end_r = mean_sd(regather_frac["1"]), mid_r = mean_sd(regather_frac["0.625"]);
    const std::string measured = fmt::format(
        "Robots engaged with the door (ρ_i summed, mean over {}–{} s), mean ± sd over {} seeds: C = L: {}; C = 5L/8: "
        "{}. "
        "Fraction of time regathering: C = L: {}; C = 5L/8: {}.",
        kRateFrom_s, kRateTo_s, noisy_seed_count(o), fmt_ms(end, 1), fmt_ms(mid, 1), fmt_ms(end_r, 2),
        fmt_ms(mid_r, 2));
    claims.push_back(
        {{"id", "end_loses_robots"},
         {"section", "§IV.a, Fig. 2"},
         {"claim", "Pushing at the end of the door (C = L) loses robots: they slip past its end, fewer push."},
         {"measured", measured},
         {"values",
          {{"engaged_C_L", json_ms(end, engaged["1"])},
           {"engaged_C_5L8", json_ms(mid, engaged["0.625"])},
           {"regather_fraction_C_L", json_ms(end_r, regather_frac["1"])},
           {"regather_fraction_C_5L8", json_ms(mid_r, regather_frac["0.625"])}}},
         {"seeds", seeds},
         {"runs", door_runs},
         {"verdict", verdict(end.mean < mid.mean)}});
  }

  // ---- translation ----
  {
    nlohmann::json values = nlohmann::json::object(), runs = nlohmann::json::array(), tseeds = nlohmann::json::array();
    std::string measured = "Final |Δθ| (and the largest |Δθ| once the object advanced 10 m) for each start angle: ";
    bool all = true;
    for (const StartAngle& a : kStarts) {
      const std::string name = translation_name(a), d = dir(name);
      const nlohmann::json sum = read_summary(d);
      const nlohmann::json& out = sum["outcome"];
      const double fin = number_at(out, "final_abs_dtheta_deg", d + "/summary.json");
      const double mx = number_at(out, "max_abs_dtheta_after_10m_deg", d + "/summary.json");
      all = all && fin < kDthetaTolerance_deg;
      values[fmt::format("{}", a.tilt_deg)] = {{"final_abs_dtheta_deg", fin}, {"max_abs_dtheta_after_10m_deg", mx}};
      measured += fmt::format("{}°: {:.2f}° ({:.2f}°); ", a.tilt_deg, fin, mx);
      runs.push_back(name);
      tseeds.push_back(sum.value("seed", 0ULL));
      // Reference §7.3: object x at 20 s; band = the spread of the five original start angles.
      static const std::map<int, double> kOriginalX20 = {
          {30, 29.62}, {15, 29.49}, {0, 30.30}, {-15, 28.18}, {-30, 28.92}};
      const Trajectory tr = read_trajectory(d);
      const std::size_t i = row_at(tr, 20.0);
      const double x = tr.x_m[i];
      const bool ok = x >= 28.18 && x <= 30.31;
      reference.push_back(
          {{"id", fmt::format("translation_x20_{}", a.key)},
           {"quantity", fmt::format("translation, start θ = {}°: object x at t = {:.1f} s (m)", a.tilt_deg, tr.t_s[i])},
           {"original", kOriginalX20.at(a.tilt_deg)},
           {"original_min", 28.18},
           {"original_max", 30.31},
           {"band", "this angle's original value; band: the spread of the five original start angles at step 1200"},
           {"source", "reference §7.3"},
           {"measured", x},
           {"run", name},
           {"verdict", ok ? "within" : "outside"}});
    }
    values["tolerance_deg"] = kDthetaTolerance_deg;
    measured += fmt::format("all below {}°: {}.", kDthetaTolerance_deg, all ? "yes" : "no");
    claims.push_back(
        {{"id", "dtheta_converges"},
         {"section", "§IV.c, Fig. 4"},
         {"claim", "During straight translation the orientation error Δθ converges to 0 from every start angle."},
         {"measured", measured},
         {"values", values},
         {"seeds", tseeds},
         {"runs", runs},
         {"verdict", verdict(all)}});
  }

  // ---- line and pose outcomes ----
  auto goal_claim = [&](const char* id, const char* section, const char* claim, const std::string& name,
                        const char* dist_key, const char* what) {
    const std::string d = dir(name), where = d + "/summary.json";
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
    measured += fmt::format("; at the end {} {:.2f} m, angle error {:.1f}° (seed {}).", what, dist, ang,
                            sum.value("seed", 0ULL));
    claims.push_back({{"id", id},
                      {"section", section},
                      {"claim", claim},
                      {"measured", measured},
                      {"values",
                       {{"reached", reached},
                        {dist_key, dist},
                        {"final_angle_error_deg", ang},
                        {"simulated_s", sim_s},
                        {"tolerance_m", tol_m},
                        {"tolerance_deg", tol_deg}}},
                      {"seeds", {sum.value("seed", 0ULL)}},
                      {"runs", {name}},
                      {"verdict", verdict(reached)}});
  };
  goal_claim("line_reached", "§IV.d, Figs. 5–6",
             "Line following brings the object onto the line, its long axis perpendicular to it.", "line",
             "final_distance_to_line_m", "distance to the line");
  goal_claim("pose_reached", "§IV.e, Figs. 8–9",
             "Pose control (Alg. 2) brings the object to the goal position and orientation.", "pose",
             "final_position_error_m", "distance to the goal");

  // ---- perpendicular against naive pushing, over the time both runs cover ----
  {
    const Trajectory naive = read_trajectory(dir("pose-naive")), perp = read_trajectory(dir("pose"));
    const nlohmann::json sn = read_summary(dir("pose-naive")), sp = read_summary(dir("pose"));
    const double t_end = std::min(naive.t_s.back(), perp.t_s.back());
    auto stats = [&](const Trajectory& tr) {
      return std::array<double, 3>{mean_over(tr, 0, t_end, [&](std::size_t i) { return tr.regather[i] ? 1.0 : 0.0; }),
                                   mean_over(tr, 0, t_end, [&](std::size_t i) { return tr.var_m2[i]; }),
                                   mean_over(tr, 0, t_end, [&](std::size_t i) { return tr.n_contact[i]; })};
    };
    const auto a = stats(naive), b = stats(perp);
    const std::string measured = fmt::format(
        "Over the first {:.0f} s: fraction of time regathering (the swarm split, variance above the threshold): naive "
        "{:.2f}, "
        "perpendicular {:.2f}; mean swarm variance σ²_x + σ²_y: naive {:.1f} m², perpendicular {:.1f} m²; mean engaged "
        "robots: "
        "naive {:.1f}, perpendicular {:.1f} (seeds {} and {}). Verdict by the fraction of time regathering.",
        t_end, a[0], b[0], a[1], b[1], a[2], b[2], sn.value("seed", 0ULL), sp.value("seed", 0ULL));
    claims.push_back(
        {{"id", "perpendicular_splits_less"},
         {"section", "§IV.e, Fig. 7"},
         {"claim", "Pushing perpendicular to the long axis splits the swarm less than naive pushing (Alg. 1)."},
         {"measured", measured},
         {"values",
          {{"window_s", t_end},
           {"regather_fraction_naive", a[0]},
           {"regather_fraction_perpendicular", b[0]},
           {"mean_variance_naive_m2", a[1]},
           {"mean_variance_perpendicular_m2", b[1]},
           {"mean_engaged_naive", a[2]},
           {"mean_engaged_perpendicular", b[2]}}},
         {"seeds", {sn.value("seed", 0ULL), sp.value("seed", 0ULL)}},
         {"runs", {"pose-naive", "pose"}},
         {"verdict", verdict(b[0] < a[0])}});
  }

  // ---- §V: the kilobot rig's door, C = L/2 against C = L ----
  {
    std::map<std::string, std::vector<double>> turned, engaged;
    nlohmann::json runs = nlohmann::json::array(), rseeds = nlohmann::json::array();
    double t_end = 0;
    for (const RigC& c : kRigC)
      for (int s = 1; s <= rig_seed_count(o); ++s) {
        const std::string name = rig_name(c, s), d = dir(name);
        const Trajectory tr = read_trajectory(d);
        const nlohmann::json sum = read_summary(d);
        turned[c.key].push_back(std::abs(deg(tr.theta_rad.back() - tr.theta_rad.front())));
        engaged[c.key].push_back(mean_over(tr, 0, 1e300, [&](std::size_t i) { return tr.n_contact[i]; }));
        t_end = tr.t_s.back();
        runs.push_back(name);
        if (c.c == 0.5) rseeds.push_back(sum.value("seed", 0ULL));
      }
    const auto& half = turned["0.5"];
    const auto& tip = turned["1"];
    const MeanSd mh = mean_sd(half), mt = mean_sd(tip), eh = mean_sd(engaged["0.5"]), et = mean_sd(engaged["1"]);
    const double half_min = *std::min_element(half.begin(), half.end()),
                 half_max = *std::max_element(half.begin(), half.end());
    const double tip_min = *std::min_element(tip.begin(), tip.end()),
                 tip_max = *std::max_element(tip.begin(), tip.end());
    const bool agree = half_min > tip_max;
    std::string seed_list;
    for (const auto& x : rseeds)
      seed_list += (seed_list.empty() ? "" : ", ") + std::to_string(x.get<unsigned long long>());
    const std::string measured = fmt::format(
        "How far the door turned in {:.0f} s, mean ± sd [min, max] over {} seeds ({}) each: C = L/2: {}° [{:.1f}, "
        "{:.1f}]; "
        "C = L: {}° [{:.1f}, {:.1f}]. Robots touching the door (mean over the run): C = L/2: {}; C = L: {}. "
        "Verdict: agree when every C = L/2 trial turned the door further than every C = L trial.",
        t_end, half.size(), seed_list, fmt_ms(mh, 1), half_min, half_max, fmt_ms(mt, 1), tip_min, tip_max,
        fmt_ms(eh, 1), fmt_ms(et, 1));
    claims.push_back(
        {{"id", "rig_half_turns_door"},
         {"section", "§V, Figs. 10–11 (simulated rig)"},
         {"claim",
          "On the 97-kilobot rig, pushing the 91 cm door at C = L/2 turns it; at C = L the robots spread and flow "
          "past its end, and the door barely moves."},
         {"measured", measured},
         {"values",
          {{"duration_s", t_end},
           {"turned_deg_C_L2", json_ms(mh, half)},
           {"turned_deg_C_L", json_ms(mt, tip)},
           {"engaged_C_L2", json_ms(eh, engaged["0.5"])},
           {"engaged_C_L", json_ms(et, engaged["1"])}}},
         {"seeds", rseeds},
         {"runs", runs},
         {"verdict", verdict(agree)}});
  }

  // ---- reference §7.4: orientation, time until θ is within 0.5° of the first target (+30°) ----
  {
    // The originals' θ reaches +29.5° at step 144 (y0 = 10, the preset's start), 119 (y0 = 8) and
    // 91 (y0 = 5): the band is that spread over start positions.
    const std::string name = "orientation";
    const Trajectory tr = read_trajectory(dir(name));
    std::optional<double> reached_s;
    for (std::size_t i = 0; i < tr.t_s.size() && !reached_s; ++i) {
      if (std::isnan(tr.target_theta_rad[i])) continue;
      if (std::abs(tilt_deg(tr.theta_rad[i]) - tilt_deg(tr.target_theta_rad[i])) <= 0.5) reached_s = tr.t_s[i];
    }
    const double lo = 91.0 / 60, hi = 144.0 / 60;
    const double measured = reached_s.value_or(tr.t_s.back());
    reference.push_back(
        {{"id", "orientation_first_target_s"},
         {"quantity",
          reached_s
              ? std::string("orientation: time until θ is within 0.5° of the first target (s)")
              : fmt::format("orientation: time until θ is within 0.5° of the first target (s): not within {:.0f} s",
                            tr.t_s.back())},
         {"original", hi},
         {"original_min", lo},
         {"original_max", hi},
         {"band",
          "this start position's original value (step 144); band: the originals' start positions y0 = 5, 8, 10 (steps "
          "91-144)"},
         {"source", "reference §7.4"},
         {"measured", measured},
         {"run", name},
         {"verdict", reached_s && measured >= lo && measured <= hi ? "within" : "outside"}});
  }

  // ---- reference §7.5: line following, the object's x at 20, 40 and 60 s ----
  {
    // The re-run of the original and its console log (Linear.txt) at the same step; the band is
    // the two, which are equally valid outcomes of the same page.
    struct LinePoint {
      double t_s, rerun_x, log_x;
    };
    constexpr LinePoint kLine[] = {{20, 17.52, 18.08}, {40, 26.58, 27.07}, {60, 36.93, 38.52}};
    const std::string name = "line";
    const Trajectory tr = read_trajectory(dir(name));
    for (const LinePoint& p : kLine) {
      if (tr.t_s.back() < p.t_s - 1e-9) continue;  // the run is shorter (--quick)
      const std::size_t i = row_at(tr, p.t_s);
      const double lo = std::min(p.rerun_x, p.log_x), hi = std::max(p.rerun_x, p.log_x);
      reference.push_back(
          {{"id", fmt::format("line_x_{:.0f}s", p.t_s)},
           {"quantity", fmt::format("line following: object x at t = {:.1f} s (m)", tr.t_s[i])},
           {"original", p.log_x},
           {"original_min", lo},
           {"original_max", hi},
           {"band", "the original's console log (Linear.txt) and the re-run of its page at the same step"},
           {"source", "reference §7.5"},
           {"measured", tr.x_m[i]},
           {"run", name},
           {"verdict", tr.x_m[i] >= lo && tr.x_m[i] <= hi ? "within" : "outside"}});
    }
  }

  // ---- reference §7.2: door angle at 5 s and 10 s, ensemble median [min, max] ----
  struct Band {
    double t_s, median, lo, hi;
  };
  static const std::map<std::string, std::vector<Band>> kDoorBands = {
      {"1", {{5, 12.4, 11.1, 13.5}, {10, 19.4, 17.6, 21.5}}},
      {"0.75", {{5, 37.3, 35.9, 38.2}, {10, 63.8, 60.6, 64.5}}},
      {"0.625", {{5, 40.6, 39.5, 41.1}, {10, 76.9, 75.8, 79.2}}},
      {"0.5", {{5, 41.9, 39.4, 55.9}, {10, 90.4, 89.8, 90.7}}}};
  for (const CValue& c : kDoorC) {
    const std::string name = door_name(c);
    const Trajectory tr = read_trajectory(dir(name));
    for (const Band& b : kDoorBands.at(c.key)) {
      const std::size_t i = row_at(tr, b.t_s);
      const double a = tilt_deg(tr.theta_rad[i]);
      reference.push_back(
          nlohmann::json{{"id", fmt::format("door_angle_{}s_c{}", b.t_s, c.key)},
                         {"quantity", fmt::format("door, C = {}: angle at t = {:.1f} s (°)", c.label, tr.t_s[i])},
                         {"original", b.median},
                         {"original_min", b.lo},
                         {"original_max", b.hi},
                         {"band", "median [min, max] of 9 re-runs of the original with C shifted by up to 8e-12 m"},
                         {"source", "reference §7.2"},
                         {"measured", a},
                         {"run", name},
                         {"verdict", a >= b.lo && a <= b.hi ? "within" : "outside"}});
    }
  }
  return {{"quick", o.quick}, {"claims", claims}, {"reference", reference}};
}

}  // namespace gs::reports
