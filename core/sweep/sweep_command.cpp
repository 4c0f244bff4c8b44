// SPDX-License-Identifier: MIT
// `globalswarm sweep SWEEP.toml --out DIR [--jobs N] [--resume] [--quiet]`.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/cli/registry.h"
#include "core/sweep/sweep.h"

namespace {

void setup(CLI::App& app) {
  auto opt = std::make_shared<gs::sweep::SweepOptions>();
  auto file = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "Run a scenario over parameter values and seeds (locally, or under mpirun/srun over MPI ranks) and write "
      "runs.csv, aggregate.csv and plots");
  cmd->add_option("sweep", *file, "The sweep file (TOML; see core/sweep/README.md)")->required();
  cmd->add_option("--out", opt->out_dir, "Output directory (created)")->required();
  cmd->add_option("--jobs", opt->jobs,
                  "Parallel runs: local threads (default: all hardware threads); under MPI, threads per worker rank "
                  "(default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", opt->resume, "Continue the sweep in DIR; finished runs are not redone");
  cmd->add_flag("--quiet", opt->quiet, "No progress line and no summary");
  cmd->callback([opt, file] {
    gs::sweep::SweepReport r = gs::sweep::run_sweep_file(*file, *opt);
    if (r.runs == 0 || opt->quiet) return;
    fmt::print("sweep {}: {} runs ({} done before, {} run now on {}, {} failed) in {:.2f} s -> {}\n", *file, r.runs,
               r.done_before, r.executed, r.executor, r.failed, r.wall_s, opt->out_dir);
    if (r.executed > 0)
      fmt::print("coordinator: {:.1f} us per run (journal, bookkeeping)\n", 1e6 * r.coordinator_s / double(r.executed));
  });
}

}  // namespace
GS_REGISTER_COMMAND(sweep, 30, setup);
