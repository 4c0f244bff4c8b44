// SPDX-License-Identifier: MIT
#include "core/run.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <optional>

#include "core/atomic_file.h"
#include "core/outcome.h"
#include "core/progress.h"

namespace gs {

const char* const kTrajectoryColumns =
    "step,t_s,mode,object_x_m,object_y_m,object_theta_rad,mean_x_m,mean_y_m,var_x_m2,var_y_m2,cov_xy_m2,"
    "goal_x_m,goal_y_m,u_x_N,u_y_N,n_contact,torque_input_Nm,torque_contact_Nm,target_theta_rad,"
    "line_a,line_b,line_c,vmean_x_mps,vmean_y_mps,light_mask";

TrajectoryRow trajectory_row(const World& w) {
  const auto& m = w.measurement();
  const auto& c = w.command();
  return {w.step_index(),
          w.time_s(),
          c.mode,
          m.object,
          m.swarm,
          c.goal_m,
          c.u_N,
          w.n_contact(),
          w.torque_input_Nm(),
          w.torque_contact_Nm(),
          c.target_theta_rad,
          c.has_line,
          c.line,
          w.light_mask()};
}

namespace {

// Shortest round-trip text of a double; empty for NaN (no value).
std::string num(double x) { return std::isnan(x) ? std::string() : fmt::format("{}", x); }

void write_row(std::FILE* f, const TrajectoryRow& r) {
  fmt::print(f, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.step, num(r.t_s),
             to_string(r.mode), num(r.object.x_m), num(r.object.y_m), num(r.object.theta_rad), num(r.swarm.mean_m.x),
             num(r.swarm.mean_m.y), num(r.swarm.var_x_m2), num(r.swarm.var_y_m2), num(r.swarm.cov_xy_m2),
             num(r.goal_m.x), num(r.goal_m.y), num(r.u_N.x), num(r.u_N.y), r.n_contact, num(r.torque_input_Nm),
             num(r.torque_contact_Nm), num(r.target_theta_rad), r.has_line ? num(r.line.a) : "",
             r.has_line ? num(r.line.b) : "", r.has_line ? num(r.line.c) : "", num(r.swarm.mean_velocity_mps.x),
             num(r.swarm.mean_velocity_mps.y), r.light_mask >= 0 ? std::to_string(r.light_mask) : "");
}

void write_robots(std::FILE* f, const World& w) {
  auto pos = w.robot_positions();
  auto rho = w.contact_set();
  const std::string prefix = fmt::format("{},{},", w.step_index(), num(w.time_s()));
  for (std::size_t i = 0; i < pos.size(); ++i)
    fmt::print(f, "{}{},{},{},{}\n", prefix, i, num(pos[i].x), num(pos[i].y), int(rho[i]));
}

}  // namespace

RunResult run_scenario(const Scenario& s, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const long steps = std::lround(s.run.duration_s / s.physics.dt_s);
  std::optional<AtomicFile> traj, robots;
  if (!opt.out_dir.empty()) {
    make_dirs(opt.out_dir);
    // summary.json is committed last: while it is absent the folder holds no finished run, so a
    // stale one from an earlier run must not vouch for the files this run replaces.
    std::remove((opt.out_dir + "/summary.json").c_str());
    traj.emplace(opt.out_dir + "/trajectory.csv");
    robots.emplace(opt.out_dir + "/robots.csv");
    fmt::print(traj->stream(), "{}\n", kTrajectoryColumns);
    fmt::print(robots->stream(), "step,t_s,id,x_m,y_m,rho\n");
  }
  RunResult res;
  OutcomeTracker outcome(s);
  Progress progress(fmt::format("run {}", s.name), steps, opt.quiet);

  World w(s);
  auto record = [&] {
    // World::step() stops with gs::Error on NaN or escaped bodies (core/sanity.h), before
    // anything is committed.
    const TrajectoryRow row = trajectory_row(w);
    outcome.observe(row);
    if (w.step_index() % s.run.log_every == 0) {
      if (traj) write_row(traj->stream(), row);
      if (opt.keep_rows) res.rows.push_back(row);
    }
    if (robots && w.step_index() % s.run.robots_every == 0) write_robots(robots->stream(), w);
    for (auto* o : opt.observers) o->on_step(w);
  };
  record();
  long done = 0;  // steps run: all of them, or fewer once the outcome is decided
  while (done < steps) {
    w.step();
    record();
    progress.update(++done);
    if (s.run.stop_when_decided && outcome.decided()) break;
  }
  for (auto* o : opt.observers) o->on_finish(w);
  progress.finish();

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double sim_s = double(done) * s.physics.dt_s;
  res.final_object = w.measurement().object;
  auto& j = res.summary;
  j["scenario"] = s.name;
  j["seed"] = s.run.seed;
  j["steps"] = done;
  j["simulated_s"] = sim_s;
  j["wall_s"] = wall_s;
  j["real_time_factor"] = wall_s > 0 ? sim_s / wall_s : 0.0;
  j["robots"] = s.robots.count;
  j["final_object"] = {{"x_m", res.final_object.x_m},
                       {"y_m", res.final_object.y_m},
                       {"theta_rad", res.final_object.theta_rad},
                       {"theta_deg", deg(res.final_object.theta_rad)}};
  j["outcome"] = outcome.finish();
  j["time_in_mode_s"] = j["outcome"]["time_in_mode_s"];

  if (!opt.out_dir.empty()) {
    traj->commit();
    robots->commit();
    write_file_atomic(opt.out_dir + "/scenario.toml", to_toml(s));
    write_file_atomic(opt.out_dir + "/summary.json", j.dump(2) + "\n");  // last: the run is complete
  }
  return res;
}

}  // namespace gs
