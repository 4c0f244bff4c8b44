// SPDX-License-Identifier: MIT
// The report's plan: every simulation of the page in one list, and where each contact sheet
// finds its runs. Internal to the reports module (report.cpp).
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"
#include "reports/claims.h"
#include "reports/figure_def.h"
#include "reports/figure_run.h"

namespace gs::reports::detail {

/// A contact-sheet definition and the run folder of each of its [[run]]s.
struct PageSheet {
  const FigureSpec* spec;
  std::vector<std::string> run_dirs;  ///< parallel to spec->runs
};

/// A run made for a contact sheet alone (no claim run has its scenario), for the parameters table.
struct SheetOnlyRun {
  std::string name;  ///< folder under DIR/runs/: "<sheet>-<run id>"
  Scenario scenario;
  std::vector<std::string> overrides;
};

struct ReportPlan {
  /// Every simulation, longest first (keeps every core busy to the end). Keys: "f<i>/<run id>" for
  /// the plots (i indexes the specs), "claims/<name>" and "sheets/<name>" for the runs written to
  /// DIR/runs/.
  std::vector<FigureJob> jobs;
  std::vector<PageSheet> sheets;
  std::vector<SheetOnlyRun> sheet_only_runs;
  /// The run folders this report writes: removed before it runs, so that every file is from this
  /// report and none from an earlier one.
  std::vector<std::string> run_dirs;
};

/// Plans the page's simulations: the plots' runs in memory, the claim runs and the sheets' runs
/// into runs_dir. A sheet run whose resolved scenario equals a claim run's (or an earlier sheet
/// run's) is drawn from that folder instead of being run again.
ReportPlan plan_report(const std::vector<FigureSpec>& specs, const std::vector<ClaimRun>& claim_list, bool quick,
                       const std::string& runs_dir);

/// The run tables of the plots, by spec index (the "f<i>/" keys of ReportPlan::jobs), moved out
/// of `tables`.
std::vector<RunTables> tables_by_figure(RunTables& tables, std::size_t n_specs);

}  // namespace gs::reports::detail
