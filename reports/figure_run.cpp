// SPDX-License-Identifier: MIT
#include "reports/figure_run.h"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/sweep/executor.h"
#include "reports/plot/csv_export.h"
#include "reports/plot/render.h"

namespace gs::reports {

// add_derived_columns() recognises regather by this value of the mode column.
static_assert(static_cast<int>(Mode::regather) == 2, "run_table.cpp's kRegatherMode must match core's Mode");

RunTable table_from_rows(const std::vector<TrajectoryRow>& rows) {
  const std::size_t n = rows.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto col = [&](auto get) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = get(rows[i]);
    return v;
  };
  RunTable t;
  t.add("step", col([](const TrajectoryRow& r) { return static_cast<double>(r.step); }));
  t.add("t_s", col([](const TrajectoryRow& r) { return r.t_s; }));
  t.add("mode", col([](const TrajectoryRow& r) { return static_cast<double>(static_cast<int>(r.mode)); }));
  t.add("object_x_m", col([](const TrajectoryRow& r) { return r.object.x_m; }));
  t.add("object_y_m", col([](const TrajectoryRow& r) { return r.object.y_m; }));
  t.add("object_theta_rad", col([](const TrajectoryRow& r) { return r.object.theta_rad; }));
  t.add("mean_x_m", col([](const TrajectoryRow& r) { return r.swarm.mean_m.x; }));
  t.add("mean_y_m", col([](const TrajectoryRow& r) { return r.swarm.mean_m.y; }));
  t.add("var_x_m2", col([](const TrajectoryRow& r) { return r.swarm.var_x_m2; }));
  t.add("var_y_m2", col([](const TrajectoryRow& r) { return r.swarm.var_y_m2; }));
  t.add("cov_xy_m2", col([](const TrajectoryRow& r) { return r.swarm.cov_xy_m2; }));
  t.add("goal_x_m", col([](const TrajectoryRow& r) { return r.goal_m.x; }));
  t.add("goal_y_m", col([](const TrajectoryRow& r) { return r.goal_m.y; }));
  t.add("u_x_N", col([](const TrajectoryRow& r) { return r.u_N.x; }));
  t.add("u_y_N", col([](const TrajectoryRow& r) { return r.u_N.y; }));
  t.add("n_contact", col([](const TrajectoryRow& r) { return static_cast<double>(r.n_contact); }));
  t.add("torque_input_Nm", col([](const TrajectoryRow& r) { return r.torque_input_Nm; }));
  t.add("torque_contact_Nm", col([](const TrajectoryRow& r) { return r.torque_contact_Nm; }));
  t.add("target_theta_rad", col([](const TrajectoryRow& r) { return r.target_theta_rad; }));
  t.add("line_a", col([&](const TrajectoryRow& r) { return r.has_line ? r.line.a : nan; }));
  t.add("line_b", col([&](const TrajectoryRow& r) { return r.has_line ? r.line.b : nan; }));
  t.add("line_c", col([&](const TrajectoryRow& r) { return r.has_line ? r.line.c : nan; }));
  t.add("vmean_x_mps", col([](const TrajectoryRow& r) { return r.swarm.mean_velocity_mps.x; }));
  t.add("vmean_y_mps", col([](const TrajectoryRow& r) { return r.swarm.mean_velocity_mps.y; }));
  t.add("light_mask", col([&](const TrajectoryRow& r) { return r.light_mask >= 0 ? double(r.light_mask) : nan; }));
  add_derived_columns(t);
  return t;
}

std::vector<FigureJob> figure_jobs(const FigureSpec& spec, bool quick) {
  std::vector<FigureJob> jobs;
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    const RunSpec& run = spec.runs[i];
    Scenario base;
    try {
      base = load_scenario(run.scenario, run.overrides);
    } catch (const Error& e) {
      input_error(spec.source, run.line, fmt::format("run[{}]", i + 1), fmt::format("run '{}': {}", run.id, e.what()));
    }
    if (quick) base.run.duration_s = std::min(base.run.duration_s, spec.quick_duration_s);
    std::vector<unsigned long long> seeds = run.seeds;
    if (seeds.empty()) seeds.push_back(base.run.seed);
    if (quick && seeds.size() > static_cast<std::size_t>(spec.quick_seeds))
      seeds.resize(static_cast<std::size_t>(spec.quick_seeds));
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      FigureJob job{run.id, k, base};
      job.scenario.run.seed = seeds[k];
      jobs.push_back(std::move(job));
    }
  }
  return jobs;
}

RunTable run_figure_job(const FigureJob& job) {
  try {
    RunOptions ro;
    ro.quiet = true;
    ro.keep_rows = true;
    ro.out_dir = job.out_dir;
    if (!ro.out_dir.empty()) make_dirs(ro.out_dir);
    RunResult r = run_scenario(job.scenario, ro);
    return table_from_rows(r.rows);
  } catch (const Error& e) {
    // Name the run: "run 'c100' (seed 1, scenario door): <what the simulator said>".
    throw Error(fmt::format("run '{}' (seed {}, scenario {}): {}", job.run_id, job.scenario.run.seed, job.scenario.name,
                            e.what()));
  }
}

RunTables run_figure_jobs(const std::vector<FigureJob>& jobs, const FigureRunOptions& options) {
  RunTables out;
  for (const FigureJob& j : jobs) {
    auto& v = out[j.run_id];
    if (v.size() <= j.seed_index) v.resize(j.seed_index + 1);
  }
  // The runs go through the sweep engine's executor (core/sweep/executor.h): a pool with
  // dynamic hand-out, results back on this thread. Each run's table goes into its own slot.
  std::vector<RunTable> tables(jobs.size());
  std::vector<std::size_t> indices(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) indices[i] = i;
  std::atomic<bool> failed{false};
  std::mutex mu;
  std::exception_ptr error;
  sweep::RunFn fn = [&](std::size_t i, const std::string&) -> std::string {
    if (failed) return {};  // after the first error no new run starts
    try {
      tables[i] = run_figure_job(jobs[i]);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      failed = true;
    }
    return {};
  };
  const int threads = options.jobs > 0 ? options.jobs : sweep::default_jobs();
  Progress progress("simulations", static_cast<long>(jobs.size()), options.quiet);
  long done = 0;
  sweep::run_local(indices, threads, fn, [&](std::string&&) { progress.update(++done); });
  progress.finish();
  if (error) std::rethrow_exception(error);
  for (std::size_t i = 0; i < jobs.size(); ++i) out[jobs[i].run_id][jobs[i].seed_index] = std::move(tables[i]);
  return out;
}

std::vector<std::string> write_figure_files(const plot::Figure& figure, const std::string& out_dir,
                                            const std::string& name) {
  make_dirs(out_dir);
  std::vector<std::string> paths;
  for (const char* ext : {".png", ".svg", ".pdf"}) {
    std::string p = out_dir + "/" + name + ext;
    plot::save(figure, p);
    paths.push_back(p);
  }
  std::string csv = out_dir + "/" + name + ".csv";
  plot::write_figure_csv(figure, csv);
  paths.push_back(csv);
  return paths;
}

std::vector<std::string> render_figure(const FigureSpec& spec, const std::string& out_dir,
                                       const FigureRunOptions& options) {
  std::vector<FigureJob> jobs = figure_jobs(spec, options.quick);
  RunTables tables = run_figure_jobs(jobs, options);
  plot::Figure fig = build_figure(spec, tables);
  plot::validate(fig);
  return write_figure_files(fig, out_dir, spec.name);
}

std::vector<std::string> render_figures(const std::vector<FigureSpec>& specs, const std::string& out_dir,
                                        const FigureRunOptions& options) {
  // Job ids become "FIGURE-INDEX/RUN-ID" so that equal run ids of different figures stay apart.
  std::vector<FigureJob> all;
  for (std::size_t i = 0; i < specs.size(); ++i)
    for (FigureJob& j : figure_jobs(specs[i], options.quick)) {
      j.run_id = fmt::format("{}/{}", i, j.run_id);
      all.push_back(std::move(j));
    }
  RunTables tables = run_figure_jobs(all, options);
  std::vector<RunTables> per(specs.size());
  for (auto& [key, v] : tables) {
    const std::size_t slash = key.find('/');
    per[std::stoul(key.substr(0, slash))][key.substr(slash + 1)] = std::move(v);
  }
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    plot::Figure fig = build_figure(specs[i], per[i]);
    for (std::string& p : write_figure_files(fig, out_dir, specs[i].name)) paths.push_back(std::move(p));
  }
  return paths;
}

}  // namespace gs::reports
