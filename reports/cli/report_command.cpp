// SPDX-License-Identifier: MIT
// `globalswarm report --out DIR [--quick] [--seeds N] [--jobs N] [--pose-benchmark DIR[,DIR...]] [--quiet]`:
// every figure, the claims table, the pose benchmark, contact sheets, videos and DIR/index.html
// (reports/report.h).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <memory>
#include <string>

#include "core/cli/registry.h"
#include "reports/report.h"

namespace {

void setup_report(CLI::App& app) {
  auto a = std::make_shared<gs::reports::ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Render the whole figure report (HTML) from fresh simulations");
  cmd->add_option("--out", a->out_dir, "Output directory (created): index.html, figures/, runs/, videos/, claims.json")
      ->required();
  cmd->add_flag("--quick", a->quick, "Fewer seeds, shorter runs and videos (under a minute; for CI)");
  cmd->add_option("--seeds", a->seeds, "Noisy runs per claim (default 30; 5 with --quick; at least 2)")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--jobs", a->jobs, "Parallel simulations (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--pose-benchmark", a->pose_benchmark,
                  "Finished pose benchmark sweeps to draw: sweep folders (each with runs.csv) separated by commas, "
                  "or a folder of them (default: the report runs the first 12 goals itself, 4 with --quick)");
  cmd->add_flag("--quiet", a->quiet, "No progress line or summary");
  cmd->callback([a] {
    const gs::reports::ReportResult r = gs::reports::write_report(*a);
    if (!a->quiet && !r.index_html.empty()) {  // empty: an MPI worker rank
      for (const auto& n : r.notes) fmt::print("note: {}\n", n);
      std::string stages;
      for (const auto& [name, sec] : r.stages_s)
        stages += fmt::format("{}{} {:.1f} s", stages.empty() ? "" : ", ", name, sec);
      fmt::print("{} ({} files, {:.1f} s: {})\n", r.index_html, r.files.size(), r.wall_s, stages);
    }
  });
}

}  // namespace

GS_REGISTER_COMMAND(report, 62, setup_report);
