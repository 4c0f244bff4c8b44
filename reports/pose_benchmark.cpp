// SPDX-License-Identifier: MIT
#include "reports/pose_benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <optional>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/sweep/sweep_def.h"
#include "reports/claim_stats.h"
#include "reports/run_readback.h"

namespace gs::reports {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The controller's type, variant and name in the table, from the base scenario's own words (its
/// type and, for Alg. 2, its variant), so that a variant added later is named as the scenario
/// names it.
void name_controller(const std::string& base_toml, const std::string& where, PoseBenchmarkSet& set) {
  toml::table t;
  try {
    t = toml::parse(base_toml, where);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: {}", where, e.source().begin.line, e.description()));
  }
  set.type = t["controller"]["type"].value_or(std::string());
  if (set.type == "pose-naive") {
    set.controller = "Alg. 1 (pose-naive)";
  } else if (set.type == "pose") {
    set.variant = t["controller"]["pose"]["variant"].value_or(std::string("extended"));
    set.controller = set.variant == "printed" ? "Alg. 2 as printed" : fmt::format("pose, variant \"{}\"", set.variant);
  } else {
    throw Error(fmt::format("{}: field 'controller.type': \"{}\" is not a pose controller (pose or pose-naive)", where,
                            set.type));
  }
}

PoseBenchmarkSet set_from_scenario(const Scenario& s, const std::string& toml, const std::string& where,
                                   std::string source) {
  PoseBenchmarkSet set;
  name_controller(toml, where, set);
  set.source = std::move(source);
  set.preset_start = {s.object.x_m, s.object.y_m, s.object.theta_rad};
  set.width_m = s.workspace.width_m;
  set.height_m = s.workspace.height_m;
  set.object_length_m = s.object.length_m;
  set.object_width_m = s.object.width_m;
  set.duration_s = s.run.duration_s;
  return set;
}

/// The index of the first column named controller.<anything>.<suffix>, or -1.
int goal_column(const CsvReader& csv, const std::string& suffix) {
  const auto& h = csv.header();
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h[i].rfind("controller.", 0) == 0 && h[i].size() > suffix.size() + 11 &&
        h[i].compare(h[i].size() - suffix.size(), suffix.size(), suffix) == 0)
      return static_cast<int>(i);
  return -1;
}

/// A 0/1 cell (a boolean output of runs.csv).
bool flag(const CsvReader& csv, int col) {
  const double v = csv.number(col);
  if (v != 0 && v != 1)
    throw Error(fmt::format("{}:{}: column '{}': {} is neither 0 nor 1", csv.path(), csv.line(),
                            csv.header()[static_cast<std::size_t>(col)], csv.cell(col)));
  return v == 1;
}

/// Nearest-rank quantile of sorted values (NaN when empty).
double nearest_rank(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const auto k = static_cast<std::size_t>(std::max(1.0, std::ceil(q * static_cast<double>(sorted.size()))));
  return sorted[k - 1];
}

double median(const std::vector<double>& sorted) {
  const std::size_t n = sorted.size();
  if (n == 0) return kNaN;
  return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

/// {"median", "p90", "max"} (or "n" instead of "max") of the values.
nlohmann::json spread(std::vector<double> v, bool with_max) {
  std::sort(v.begin(), v.end());
  nlohmann::json j = {{"median", number_or_null(median(v))}, {"p90", number_or_null(nearest_rank(v, 0.9))}};
  if (with_max) j["max"] = number_or_null(v.empty() ? kNaN : v.back());
  else j["n"] = v.size();
  return j;
}

std::string pose_text(const Pose& p) {
  return fmt::format("({:.1f} m, {:.1f} m, {:.0f}°)", p.x_m, p.y_m, p.theta_rad * 180.0 / std::numbers::pi);
}

/// One row of the table over `runs`.
nlohmann::json table_row(const PoseBenchmarkSet& set, const std::string& start, const nlohmann::json& noise,
                         const std::vector<const PoseBenchmarkRun*>& runs, double level) {
  std::size_t held = 0, errors = 0;
  std::map<std::string, int> causes = {{"wall", 0}, {"split", 0}, {"timeout", 0}};
  std::vector<double> t, axis, angle;
  double sim_s = 0;
  for (const PoseBenchmarkRun* r : runs) {
    if (!r->ok) {
      ++errors;
      continue;
    }
    if (r->held) {
      ++held;
      t.push_back(r->time_to_goal_s);
    } else {
      ++causes[r->failure];
    }
    axis.push_back(std::max(std::abs(r->final_dx_m), std::abs(r->final_dy_m)));
    angle.push_back(r->final_angle_error_deg);
    if (std::isfinite(r->simulated_s)) sim_s += r->simulated_s;
  }
  const stats::Interval w = stats::wilson(held, runs.size(), level);
  return {{"controller", set.controller},
          {"source", set.source},
          {"start", start},
          {"noise_N", noise},
          {"runs", runs.size()},
          {"held", held},
          {"success", stats::to_json(w, "value")},
          {"time_to_goal_s", spread(t, false)},
          {"final_axis_error_m", spread(axis, true)},
          {"final_angle_error_deg", spread(angle, true)},
          {"failures", causes},
          {"errors", errors},
          {"simulated_s", sim_s}};
}

}  // namespace

bool same_pose(const Pose& a, const Pose& b) {
  return std::abs(a.x_m - b.x_m) < 1e-9 && std::abs(a.y_m - b.y_m) < 1e-9 && std::abs(a.theta_rad - b.theta_rad) < 1e-9;
}

PoseBenchmarkGroups pose_benchmark_groups(const PoseBenchmarkSet& set) {
  PoseBenchmarkGroups g;
  for (const PoseBenchmarkRun& r : set.runs) {
    if (std::none_of(g.starts.begin(), g.starts.end(), [&](const Pose& p) { return same_pose(p, r.start); }))
      g.starts.push_back(r.start);
    if (std::find(g.noises_N.begin(), g.noises_N.end(), r.noise_N) == g.noises_N.end()) g.noises_N.push_back(r.noise_N);
  }
  return g;
}

std::vector<std::string> pose_benchmark_dirs(const std::string& arg) {
  std::vector<std::string> dirs;
  std::size_t a = 0;
  while (a <= arg.size()) {
    const std::size_t b = std::min(arg.find(',', a), arg.size());
    const std::string d = arg.substr(a, b - a);
    a = b + 1;
    if (d.empty()) continue;
    if (fs::is_regular_file(fs::path(d) / "runs.csv")) {
      dirs.push_back(d);
      continue;
    }
    if (!fs::is_directory(d))
      throw Error(
          fmt::format("--pose-benchmark: {} is not a folder (give sweep folders holding runs.csv, or a folder "
                      "of them, separated by commas)",
                      d));
    std::vector<std::string> sub;
    for (const auto& e : fs::directory_iterator(d))
      if (e.is_directory() && fs::is_regular_file(e.path() / "runs.csv")) sub.push_back(e.path().string());
    if (sub.empty())
      throw Error(
          fmt::format("--pose-benchmark: {} holds no runs.csv, and no sub-folder of it does (a finished "
                      "`globalswarm sweep core/sweep/examples/pose_benchmark.toml --out DIR` writes DIR/runs.csv)",
                      d));
    std::sort(sub.begin(), sub.end());
    dirs.insert(dirs.end(), sub.begin(), sub.end());
  }
  if (dirs.empty()) throw Error("--pose-benchmark: no folder given");
  return dirs;
}

PoseBenchmarkSet read_pose_benchmark_sweep(const std::string& dir) {
  const std::string base_path = dir + "/base_scenario.toml";
  if (!fs::is_regular_file(base_path))
    throw Error(fmt::format("{}: missing (a sweep folder holds the base scenario it ran)", base_path));
  const std::string base_toml = read_file(base_path);
  // Written with every key of every table (a sweep's base), so its unread settings are no news.
  ScenarioWarnings unread;
  const Scenario base = load_scenario_text(base_toml, base_path, {}, &unread);
  PoseBenchmarkSet set = set_from_scenario(base, base_toml, base_path, dir);
  const std::optional<Pose> base_goal = goal_pose(base.controller);

  CsvReader csv(dir + "/runs.csv");
  const int status = csv.require("status");
  const int gx = goal_column(csv, ".x_m"), gy = goal_column(csv, ".y_m"), gt = goal_column(csv, ".theta_rad");
  if ((gx < 0 || gy < 0 || gt < 0) && !base_goal)
    throw Error(fmt::format("{}:1: no goal columns (controller.<table>.x_m, .y_m, .theta_rad) and no goal in {}",
                            csv.path(), base_path));
  const int sx = csv.find("object.x_m"), sy = csv.find("object.y_m"), st = csv.find("object.theta_rad");
  const int noise = csv.find("noise.brownian_force_N"), sim = csv.find("simulated_s");
  const int held = csv.require("outcome.held"), t_goal = csv.require("outcome.time_to_goal_s"),
            dx = csv.require("outcome.final_dx_m"), dy = csv.require("outcome.final_dy_m"),
            angle = csv.require("outcome.final_angle_error_deg"), wall = csv.require("outcome.failure_wall"),
            split = csv.require("outcome.failure_split"), timeout = csv.require("outcome.failure_timeout");
  auto value = [&](int col, double def) { return col >= 0 ? csv.number(col) : def; };
  while (csv.next()) {
    PoseBenchmarkRun r;
    r.goal = {value(gx, base_goal ? base_goal->x_m : 0), value(gy, base_goal ? base_goal->y_m : 0),
              value(gt, base_goal ? base_goal->theta_rad : 0)};
    r.start = {value(sx, set.preset_start.x_m), value(sy, set.preset_start.y_m), value(st, set.preset_start.theta_rad)};
    r.noise_N = value(noise, base.noise.brownian_force_N);
    r.ok = csv.cell(status) == "ok";
    if (r.ok) {
      r.held = flag(csv, held);
      if (r.held) r.time_to_goal_s = csv.number(t_goal);
      r.final_dx_m = csv.number(dx);
      r.final_dy_m = csv.number(dy);
      r.final_angle_error_deg = csv.number(angle);
      for (auto [col, cause] : {std::pair{wall, "wall"}, std::pair{split, "split"}, std::pair{timeout, "timeout"}})
        if (flag(csv, col)) r.failure = cause;
      if (!r.held && r.failure.empty())
        throw Error(
            fmt::format("{}:{}: a run that did not hold its goal has no failure cause (outcome.failure_wall, "
                        "_split and _timeout are all 0)",
                        csv.path(), csv.line()));
      if (sim >= 0) r.simulated_s = csv.number(sim);
    } else if (csv.cell(status) != "error") {
      throw Error(fmt::format("{}:{}: column 'status': '{}' is neither ok nor error", csv.path(), csv.line(),
                              csv.cell(status)));
    }
    set.runs.push_back(r);
  }
  if (set.runs.empty()) throw Error(fmt::format("{}: no runs", csv.path()));
  return set;
}

std::vector<ClaimRun> pose_subset_runs(int goals, double duration_s) {
  const sweep::SweepDef def = sweep::parse_sweep(pose_benchmark_toml(), "core/sweep/examples/pose_benchmark.toml");
  const std::string base = sweep::resolve_base_scenario(def, ".");
  // The goals are the first parameter (a group of keys taken together); every other parameter
  // takes its first value, and each point its first seed.
  std::size_t goal_keys = 1;
  while (goal_keys < def.parameters.size() && def.parameters[goal_keys].with_previous) ++goal_keys;
  const std::vector<sweep::Value> first = sweep::point_values(def, 0);
  std::vector<ClaimRun> runs;
  for (std::size_t i = 0; i < def.runs() && static_cast<int>(runs.size()) < goals; i += def.seeds_per_point()) {
    sweep::RunSpec spec = sweep::run_spec(def, i);
    bool others_first = true;
    for (std::size_t p = goal_keys; p < def.parameters.size(); ++p)
      if (!(spec.values[p] == first[p])) others_first = false;
    if (!others_first) continue;
    if (duration_s > 0) spec.overrides.push_back(fmt::format("run.duration_s={}", duration_s));
    spec.overrides.push_back("run.robots_every=6000");  // measured, not drawn
    ClaimRun r;
    r.name = fmt::format("pose_goal_{:02}", runs.size() + 1);
    r.scenario = sweep::run_scenario_of(base, spec);
    r.overrides = def.overrides;
    r.overrides.insert(r.overrides.end(), spec.overrides.begin(), spec.overrides.end());
    r.overrides.push_back(fmt::format("run.seed={}", spec.seed));
    const std::optional<Pose> g = goal_pose(r.scenario.controller);
    r.summary = fmt::format("pose benchmark, goal {} of the benchmark's list {}, preset start, no noise",
                            runs.size() + 1, g ? pose_text(*g) : std::string());
    runs.push_back(std::move(r));
  }
  return runs;
}

PoseBenchmarkSet read_pose_subset(const std::string& runs_dir, const std::vector<ClaimRun>& runs) {
  if (runs.empty()) throw Error("pose benchmark: no runs");
  const Scenario& s0 = runs.front().scenario;
  PoseBenchmarkSet set = set_from_scenario(s0, to_toml(s0), runs.front().name + "/scenario.toml", "runs/pose_goal_*");
  for (const ClaimRun& c : runs) {
    const std::string d = runs_dir + "/" + c.name, where = d + "/summary.json";
    const nlohmann::json sum = detail::read_summary(d);
    const nlohmann::json& out = sum["outcome"];
    PoseBenchmarkRun r;
    r.goal = goal_pose(c.scenario.controller).value_or(Pose{});
    r.start = {c.scenario.object.x_m, c.scenario.object.y_m, c.scenario.object.theta_rad};
    r.noise_N = c.scenario.noise.brownian_force_N;
    r.held = detail::bool_at(out, "held", where);
    if (r.held) r.time_to_goal_s = detail::number_at(out, "time_to_goal_s", where);
    r.final_dx_m = detail::number_at(out, "final_dx_m", where);
    r.final_dy_m = detail::number_at(out, "final_dy_m", where);
    r.final_angle_error_deg = detail::number_at(out, "final_angle_error_deg", where);
    if (!r.held) {
      const auto f = out.find("failure");
      if (f == out.end() || !f->is_string())
        throw Error(fmt::format("{}: \"failure\" must be \"wall\", \"split\" or \"timeout\"", where));
      r.failure = f->get<std::string>();
      if (r.failure != "wall" && r.failure != "split" && r.failure != "timeout")
        throw Error(
            fmt::format("{}: \"failure\" must be \"wall\", \"split\" or \"timeout\", not \"{}\"", where, r.failure));
    }
    r.simulated_s = detail::number_at(sum, "simulated_s", where);
    set.runs.push_back(r);
  }
  return set;
}

nlohmann::json pose_benchmark_table(const std::vector<PoseBenchmarkSet>& sets, double level) {
  nlohmann::json rows = nlohmann::json::array();
  for (const PoseBenchmarkSet& set : sets) {
    const PoseBenchmarkGroups groups = pose_benchmark_groups(set);
    const std::vector<Pose>& starts = groups.starts;
    const std::vector<double>& noises = groups.noises_N;
    auto start_text = [&](const Pose& p) {
      return (same_pose(p, set.preset_start) ? "the preset's " : "drawn ") + pose_text(p);
    };
    std::size_t group_rows = 0;
    for (const Pose& s : starts)
      for (double n : noises) {
        std::vector<const PoseBenchmarkRun*> g;
        for (const PoseBenchmarkRun& r : set.runs)
          if (same_pose(r.start, s) && r.noise_N == n) g.push_back(&r);
        if (g.empty()) continue;
        rows.push_back(table_row(set, start_text(s), n, g, level));
        ++group_rows;
      }
    if (starts.size() > 1)
      for (double n : noises) {
        std::vector<const PoseBenchmarkRun*> g;
        for (const PoseBenchmarkRun& r : set.runs)
          if (r.noise_N == n) g.push_back(&r);
        rows.push_back(table_row(set, "every start", n, g, level));
      }
    if (noises.size() > 1 && group_rows > 1) {
      std::vector<const PoseBenchmarkRun*> g;
      for (const PoseBenchmarkRun& r : set.runs) g.push_back(&r);
      rows.push_back(table_row(set, "every start", "every level", g, level));
    }
  }
  return rows;
}

std::string pose_benchmark_runs_csv(const std::vector<PoseBenchmarkSet>& sets) {
  std::string out =
      "controller_type,variant,start_x_m,start_y_m,start_theta_rad,noise_N,goal_x_m,goal_y_m,goal_theta_rad,status,"
      "held,"
      "time_to_goal_s,final_dx_m,final_dy_m,final_angle_error_deg,failure,simulated_s\n";
  auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
  for (const PoseBenchmarkSet& set : sets)
    for (const PoseBenchmarkRun& r : set.runs) {
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", set.type, set.variant, r.start.x_m,
                         r.start.y_m, r.start.theta_rad, r.noise_N, r.goal.x_m, r.goal.y_m, r.goal.theta_rad,
                         r.ok ? "ok" : "error", r.ok ? (r.held ? "1" : "0") : "", num(r.time_to_goal_s),
                         r.ok ? num(r.final_dx_m) : "", r.ok ? num(r.final_dy_m) : "",
                         r.ok ? num(r.final_angle_error_deg) : "", r.failure, num(r.simulated_s));
    }
  return out;
}

}  // namespace gs::reports
