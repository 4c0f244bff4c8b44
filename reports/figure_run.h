// SPDX-License-Identifier: MIT
// Running the simulations a figure definition names, and writing the figure's files.
//
// Why it exists: `globalswarm figure` and `globalswarm report` both turn a FigureSpec into
// DIR/NAME.{png,svg,pdf,csv}; the runs are independent simulations and go in parallel.
#pragma once

#include <string>
#include <vector>

#include "core/run.h"
#include "core/scenario.h"
#include "reports/figure_build.h"
#include "reports/figure_def.h"

namespace gs::reports {

struct FigureRunOptions {
  bool quick = false;  ///< runs capped at the spec's quick_duration_s, at most quick_seeds seeds
  int jobs = 0;        ///< parallel simulations; 0 = all cores
  bool quiet = false;  ///< no progress line
};

/// A RunTable of trajectory rows: the kTrajectoryColumns (mode as its numeric value, absent
/// line coefficients as NaN) plus the derived columns of run_table.h.
RunTable table_from_rows(const std::vector<TrajectoryRow>& rows);

/// One simulation a figure needs: which run and seed, and the resolved scenario.
struct FigureJob {
  std::string run_id;
  std::size_t seed_index = 0;
  Scenario scenario;
  std::string out_dir;  ///< empty: in memory only; else the run's files are also written there
};

/// The simulations of a figure, scenarios loaded and overridden (seed, --quick duration).
/// Throws gs::Error naming the definition's file and line for an unknown scenario or a bad
/// override.
std::vector<FigureJob> figure_jobs(const FigureSpec& spec, bool quick);

/// Runs one job (its files into out_dir when set) and returns its table. Throws gs::Error naming
/// the run ("run 'ID' (seed S, scenario NAME): ...").
RunTable run_figure_job(const FigureJob& job);

/// Runs jobs on `jobs` threads (0 = all cores) with the sweep engine's executor (core/sweep/executor.h:
/// dynamic hand-out); after the first error no new run starts, and it is rethrown when all stop.
RunTables run_figure_jobs(const std::vector<FigureJob>& jobs, const FigureRunOptions& options);

/// Writes DIR/NAME.png, .svg, .pdf and .csv (each atomically; DIR is created) and returns
/// their paths.
std::vector<std::string> write_figure_files(const plot::Figure& figure, const std::string& out_dir,
                                            const std::string& name);

/// figure_jobs + run_figure_jobs + build_figure + write_figure_files.
std::vector<std::string> render_figure(const FigureSpec& spec, const std::string& out_dir,
                                       const FigureRunOptions& options);

/// Several figures with all their simulations in one pool (keeps every core busy across
/// figures, as `globalswarm report` needs). Writes DIR/NAME.* for each; returns all paths.
std::vector<std::string> render_figures(const std::vector<FigureSpec>& specs, const std::string& out_dir,
                                        const FigureRunOptions& options);

}  // namespace gs::reports
