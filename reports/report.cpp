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

/// The report on this process; with `ranks`, its simulations go to the MPI worker ranks.
ReportResult write_report_with(const ReportOptions& o, bool ranks) {
  if (o.out_dir.empty()) throw Error("report: --out is empty");
  ReportResult result;
  StageClock clock(result.stages_s);
  // The embedded tables are checked before anything runs.
  reference_values();
  discrepancies();
  const std::string root = o.out_dir, runs_dir = root + "/runs";
  make_dirs(root + "/figures");
  make_dirs(runs_dir);

  // Plan: every simulation in one pool, figure runs in memory, claim and sheet runs to DIR/runs.
  const std::vector<FigureSpec> specs = page_specs();
  ClaimOptions co;
  co.quick = o.quick;
  co.seeds = o.seeds;
  const std::vector<ClaimRun> claim_list = claim_runs(co);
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
  clock.lap("claims");

  // Contact sheets and videos.
  const detail::MediaOutputs media = detail::render_media(o, claim_list, plan.sheets);
  for (const auto& f : media.files) result.files.push_back(rel(f, root));
  result.notes = media.notes;
  clock.lap("sheets and videos");

  // The page.
  const detail::ReportPage page{o,     specs,           claim_list,       plan.sheet_only_runs, claims,
                                media, result.stages_s, plan.jobs.size(), clock.total_s()};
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
    ClaimOptions co;
    co.quick = o.quick;
    co.seeds = o.seeds;
    jobs = detail::plan_report(page_specs(), claim_runs(co), o.quick, o.out_dir + "/runs").jobs;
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
