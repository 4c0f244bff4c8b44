// SPDX-License-Identifier: MIT
#include "reports/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/sweep/mpi.h"
#include "reports/claim_figures.h"
#include "reports/claims.h"
#include "reports/discrepancies.h"
#include "reports/figure_run.h"
#include "reports/plot/render.h"
#include "reports/pose_benchmark.h"
#include "reports/reference_values.h"
#include "reports/report_html.h"
#include "reports/report_media.h"
#include "reports/report_mpi.h"
#include "reports/report_plan.h"

namespace gs::reports {

namespace fs = std::filesystem;

namespace {

/// Every built-in figure definition, in the page's order: section "paper" first, then
/// "beyond"; within a section by order, then name.
std::vector<FigureSpec> page_specs() {
  std::vector<FigureSpec> specs;
  for (const BuiltinFigure& b : builtin_figures()) specs.push_back(load_figure_spec(b.name));
  std::stable_sort(specs.begin(), specs.end(), [](const FigureSpec& a, const FigureSpec& b) {
    const bool pa = a.section == "paper", pb = b.section == "paper";
    if (pa != pb) return pa;
    if (a.order != b.order) return a.order < b.order;
    return a.name < b.name;
  });
  return specs;
}

std::string rel(const std::string& path, const std::string& root) {
  return fs::path(path).lexically_relative(root).generic_string();
}

/// Builds each plot from its run tables and writes DIR/figures/NAME.{png,svg,pdf,csv}; returns
/// the files, relative to root.
std::vector<std::string> draw_plots(const std::vector<FigureSpec>& specs, RunTables& tables, const std::string& root) {
  std::vector<std::string> files;
  std::vector<RunTables> per = detail::tables_by_figure(tables, specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].kind != FigureKind::plot) continue;
    plot::Figure fig = build_figure(specs[i], per[i]);
    plot::validate(fig);
    for (std::string& p : write_figure_files(fig, root + "/figures", specs[i].name)) files.push_back(rel(p, root));
  }
  return files;
}

/// Wall seconds since the previous lap (or the start), recorded under a stage's name.
class StageClock {
 public:
  using Clock = std::chrono::steady_clock;
  explicit StageClock(std::vector<std::pair<std::string, double>>& stages) : stages_(stages) {}
  void lap(const char* stage) {
    const auto now = Clock::now();
    stages_.emplace_back(stage, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }
  double total_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  std::vector<std::pair<std::string, double>>& stages_;
  Clock::time_point start_ = Clock::now(), last_ = start_;
};

}  // namespace

std::vector<std::string> report_figure_names() {
  std::vector<std::string> v;
  for (const FigureSpec& s : page_specs()) v.push_back(s.name);
  return v;
}

namespace {

/// Goals of the report's own pose benchmark subset, and the quick runs' length (s; the full
/// report runs them as the benchmark does).
constexpr int kSubsetGoals = 12, kQuickSubsetGoals = 4;
constexpr double kQuickSubsetDuration_s = 60;

/// The runs the report makes: the claims', and without finished benchmark sweeps the pose
/// benchmark subset (appended, so that they are planned, written and listed as claim runs are).
std::vector<ClaimRun> report_runs(const ReportOptions& o, std::vector<ClaimRun>* subset = nullptr) {
  ClaimOptions co;
  co.quick = o.quick;
  co.seeds = o.seeds;
  std::vector<ClaimRun> runs = claim_runs(co);
  if (o.pose_benchmark.empty()) {
    std::vector<ClaimRun> s =
        pose_subset_runs(o.quick ? kQuickSubsetGoals : kSubsetGoals, o.quick ? kQuickSubsetDuration_s : 0);
    runs.insert(runs.end(), s.begin(), s.end());
    if (subset) *subset = std::move(s);
  }
  return runs;
}

/// The pose benchmark: its table (DIR/pose_benchmark.json), its runs (pose_benchmark_runs.csv)
/// and its map (figures/pose_success_map.*), from the sweeps or the subset's runs.
nlohmann::json write_pose_benchmark(const ReportOptions& o, const std::vector<PoseBenchmarkSet>& sets,
                                    const std::string& root, std::vector<std::string>& files) {
  const double level = reference_values().statistics.level;
  nlohmann::json j = {{"from_sweeps", !o.pose_benchmark.empty()},
                      {"quick", o.quick},
                      {"level", level},
                      {"rows", pose_benchmark_table(sets, level)},
                      {"sources", nlohmann::json::array()}};
  for (const PoseBenchmarkSet& s : sets)
    j["sources"].push_back(
        {{"controller", s.controller}, {"source", s.source}, {"runs", s.runs.size()}, {"duration_s", s.duration_s}});
  write_file_atomic(root + "/pose_benchmark.json", j.dump(2) + "\n");
  write_file_atomic(root + "/pose_benchmark_runs.csv", pose_benchmark_runs_csv(sets));
  files.push_back("pose_benchmark.json");
  files.push_back("pose_benchmark_runs.csv");
  const plot::Figure map = pose_success_map(sets);
  plot::validate(map);
  for (const char* ext : {".png", ".svg", ".pdf"}) {
    plot::save(map, root + "/figures/pose_success_map" + ext);
    files.push_back(std::string("figures/pose_success_map") + ext);
  }
  return j;
}

/// The report on this process; with `ranks`, its simulations go to the MPI worker ranks.
ReportResult write_report_with(const ReportOptions& o, bool ranks) {
  if (o.out_dir.empty()) throw Error("report: --out is empty");
  ReportResult result;
  StageClock clock(result.stages_s);
  // The embedded tables are checked before anything runs.
  reference_values();
  discrepancies();
  // Finished benchmark sweeps are read first: a bad folder fails before anything is written.
  std::vector<PoseBenchmarkSet> pose_sets;
  if (!o.pose_benchmark.empty())
    for (const std::string& d : pose_benchmark_dirs(o.pose_benchmark))
      pose_sets.push_back(read_pose_benchmark_sweep(d));
  const std::string root = o.out_dir, runs_dir = root + "/runs";
  make_dirs(root + "/figures");
  make_dirs(runs_dir);

  // Plan: every simulation in one pool, figure runs in memory, claim and sheet runs to DIR/runs.
  const std::vector<FigureSpec> specs = page_specs();
  ClaimOptions co;
  co.quick = o.quick;
  co.seeds = o.seeds;
  std::vector<ClaimRun> subset;
  const std::vector<ClaimRun> claim_list = report_runs(o, &subset);
  const detail::ReportPlan plan = detail::plan_report(specs, claim_list, o.quick, runs_dir);
  for (const std::string& d : plan.run_dirs) fs::remove_all(d);

  // Run, then draw the plots.
  FigureRunOptions fo;
  fo.quick = o.quick;
  fo.jobs = o.jobs;
  fo.quiet = o.quiet;
  RunTables tables = ranks ? detail::run_jobs_on_ranks(plan.jobs, fo) : run_figure_jobs(plan.jobs, fo);
  clock.lap("simulations");
  result.files = draw_plots(specs, tables, root);
  clock.lap("figures");

  // The claims, from the written runs.
  const nlohmann::json claims = compute_claims(runs_dir, co);
  write_file_atomic(root + "/claims.json", claims.dump(2) + "\n");
  result.files.push_back("claims.json");
  {
    plot::Figure band = door_band_figure(claims);
    plot::validate(band);
    for (std::string& f : write_figure_files(band, root + "/figures", "door_c_band"))
      result.files.push_back(rel(f, root));
  }
  if (pose_sets.empty()) pose_sets.push_back(read_pose_subset(runs_dir, subset));
  const nlohmann::json pose = write_pose_benchmark(o, pose_sets, root, result.files);
  clock.lap("claims");

  // Contact sheets and videos.
  const detail::MediaOutputs media = detail::render_media(o, claim_list, plan.sheets);
  for (const auto& f : media.files) result.files.push_back(rel(f, root));
  result.notes = media.notes;
  clock.lap("sheets and videos");

  // The page.
  const detail::ReportPage page{o,    specs, claim_list,      plan.sheet_only_runs, claims,
                                pose, media, result.stages_s, plan.jobs.size(),     clock.total_s()};
  result.index_html = root + "/index.html";
  write_file_atomic(result.index_html, detail::report_html(page));
  result.files.push_back("index.html");
  result.wall_s = clock.total_s();
  return result;
}

/// A worker rank: the same plan as rank 0's, then the jobs rank 0 hands out.
void serve_report(const ReportOptions& o, int rank) {
  std::vector<FigureJob> jobs;
  std::string error;
  try {
    jobs = detail::plan_report(page_specs(), report_runs(o), o.quick, o.out_dir + "/runs").jobs;
  } catch (const Error& e) {
    error = e.what();
  }
  detail::serve_jobs(jobs, error, o.jobs > 0 ? o.jobs : 1, fmt::format("rank{}", rank));
}

}  // namespace

ReportResult write_report(const ReportOptions& o) {
  namespace mpi = sweep::mpi;
  if (!mpi::built() && mpi::launched() && mpi::launcher_size() > 1)
    // Each rank would write the whole report into the same folder.
    throw Error(fmt::format(
        "report: this is rank {} of {} of an MPI launch (mpirun, mpiexec or srun), but this globalswarm was built "
        "without MPI: every rank would write the whole report into {}. Rebuild with MPI (libopenmpi-dev, cmake "
        "-DGS_WITH_MPI=ON), or run it once without the launcher: globalswarm report --out {} --jobs N",
        mpi::launcher_rank(), mpi::launcher_size(), o.out_dir, o.out_dir));
  if (!mpi::built() || !mpi::launched()) return write_report_with(o, false);
  mpi::Session session;
  if (session.size() == 1) return write_report_with(o, false);
  if (session.rank() != 0) {
    serve_report(o, session.rank());
    return {};
  }
  try {
    return write_report_with(o, true);
  } catch (const Error& e) {
    // The workers may wait for work or for the plan: end every rank.
    fmt::print(stderr, "globalswarm: error: {}\n", e.what());
    std::fflush(stderr);
    session.abort(2);
  }
}

}  // namespace gs::reports
