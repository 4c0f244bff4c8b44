// SPDX-License-Identifier: MIT
// `globalswarm sweep` as a library call: load the sweep file, run what is left, write the results.
//
//   DIR/journal.log      one checksummed line per finished run (journal.h); the source of truth
//   DIR/runs.csv         one row per run, sorted by run index (rebuilt atomically from the journal)
//   DIR/aggregate.csv    per parameter point: runs, failures, n, mean, sd, quantiles per output
//   DIR/sweep.toml       the sweep file as given; DIR/base_scenario.toml the resolved base
//   DIR/runs/NNNNNN/     each run's files, when [outputs] trajectory = true
//   + whatever the registered ResultWriters add (reports/: DIR/plots/*.png, *.svg)
#pragma once

#include <string>
#include <vector>

#include "core/sweep/executor.h"
#include "core/sweep/sweep_def.h"

namespace gs::sweep {

struct SweepOptions {
  std::string out_dir;
  int jobs = 0;         ///< local threads (0 = all hardware threads); under MPI: threads per worker rank (0 = 1)
  bool resume = false;  ///< continue from DIR/journal.log
  bool quiet = false;   ///< no progress line, no summary line
  double sync_interval_s = 0.5;    ///< journal fdatasync interval
  double rebuild_interval_s = 10;  ///< runs.csv is also rebuilt this often while the sweep runs
  bool write_results = true;       ///< runs.csv, aggregate.csv and the result writers at the end
};

struct SweepReport {
  std::size_t runs = 0;         ///< in the sweep
  std::size_t done_before = 0;  ///< found in the journal (--resume)
  std::size_t executed = 0;     ///< run now
  std::size_t failed = 0;       ///< among all runs in runs.csv
  double wall_s = 0;
  /// Time the coordinating thread spent on finished runs (journal append, bookkeeping, and
  /// under MPI the reply with the next run), in total: divided by `executed` it is the
  /// coordinator's overhead per run.
  double coordinator_s = 0;
  std::string executor;  ///< "2 threads", "MPI: 2 worker ranks x 1 thread"
  std::vector<std::string> files;
};

/// The local (or MPI rank 0) engine for a parsed sweep and resolved base scenario. `fn`
/// replaces the simulation (benchmarks); by default each run is run_row(). `mpi_workers` > 0
/// hands runs to that many MPI worker ranks instead of local threads.
SweepReport execute_sweep(const SweepDef& def, const std::string& sweep_text, const std::string& base_toml,
                          const SweepOptions& options, const RunFn* fn = nullptr, int mpi_workers = 0);

/// The whole command: local, or under an MPI launcher as coordinator (rank 0) or worker.
/// Returns the report on rank 0 (workers return an empty report with runs = 0).
SweepReport run_sweep_file(const std::string& path, const SweepOptions& options);

/// Checks the output paths on a one-step run of the first point (or of the base scenario if
/// the first point's values fail validation), so that a typo fails before hours of runs.
/// Throws gs::input_error naming the sweep file's line.
void preflight(const SweepDef& def, const std::string& base_toml);

/// The default RunFn: run_row() of the sweep, as a journal payload.
RunFn simulation_fn(const SweepDef& def, const std::string& base_toml, const std::string& out_dir);

/// Rebuilds runs.csv from the journal alone (used by execute_sweep; exposed for tests).
void write_runs_csv(const SweepDef& def, const std::string& journal_path, const std::string& out_path);

}  // namespace gs::sweep
