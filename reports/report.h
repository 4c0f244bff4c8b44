// SPDX-License-Identifier: MIT
// `globalswarm report`: every figure of the paper from fresh simulations, in one HTML page.
//
// Why it exists: it is what the project is for, the paper reproduced from fresh simulations and its
// claims tested over seeds, in one page. write_report() runs all the simulations the figures
// and the claims need in one thread pool (figure runs in memory; claim runs written to
// DIR/runs/<name>/ so that the claims, contact sheets and videos are computed from files), then
// writes
//   DIR/figures/NAME.{png,svg,pdf,csv}   every built-in figure definition (reports/figures/)
//   DIR/figures/fig6.png, fig7.png, fig9.png   contact sheets (need a GL context)
//   DIR/videos/NAME.mp4                  one short video per task (GL context and ffmpeg)
//   DIR/claims.json                      compute_claims() of reports/claims.h
//   DIR/pose_benchmark.json, pose_benchmark_runs.csv, figures/pose_success_map.{png,svg,pdf}
//                                        the pose benchmark's table, runs and success map
//                                        (reports/pose_benchmark.h)
//   DIR/index.html                       figures, captions, claims, parameters, discrepancies,
//                                        software versions and seeds
// Without a GL context (or ffmpeg) the sheets and videos are left out and the page says why.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gs::reports {

struct ReportOptions {
  std::string out_dir;
  bool quick = false;  ///< fewer seeds, shorter runs and videos (CI: under a minute)
  /// Noisy runs per claim; 0: 30, or 5 with quick (reports/reference_values.toml, [statistics]).
  int seeds = 0;
  int jobs = 0;  ///< parallel simulations; 0 = all cores
  /// Finished pose benchmark sweeps to draw (pose_benchmark.h: a comma-separated list of sweep
  /// folders, or a folder of them); empty: the report runs the first 12 goals itself (4 with quick).
  std::string pose_benchmark;
  bool quiet = false;  ///< no progress line
};

struct ReportResult {
  std::string index_html;          ///< path of DIR/index.html
  std::vector<std::string> files;  ///< every file written, relative to DIR
  std::vector<std::string> notes;  ///< what was skipped and why (also in the HTML)
  double wall_s = 0;
  /// Wall seconds of each stage: simulations, figures, claims, sheets and videos.
  std::vector<std::pair<std::string, double>> stages_s;
};

/// Writes the report. Throws gs::Error when a simulation or a figure fails. Under an MPI launch
/// of several ranks (`mpirun -n K globalswarm report`) rank 0 writes the report and ranks 1..K-1
/// run its simulations (`jobs` threads each, default 1), as `globalswarm sweep` does; a worker
/// rank returns an empty result (no index_html). A binary built without MPI refuses such a launch.
ReportResult write_report(const ReportOptions& options);

/// Every built-in figure definition (reports/figures/*.toml), in the page's order: those with
/// section = "paper" by their order (the paper's figure number), then the ones beyond the paper.
/// A new definition goes on the page by itself; `globalswarm figure NAME` renders any of them.
std::vector<std::string> report_figure_names();

/// The values of every src="..." and href="..." attribute of an HTML text, in order
/// (for the test that every referenced file exists).
std::vector<std::string> html_references(const std::string& html);

}  // namespace gs::reports
