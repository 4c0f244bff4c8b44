// SPDX-License-Identifier: MIT
// The report's page, DIR/index.html, from what the report made. Internal to the reports module
// (report.cpp); html_references() is public (report.h).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/claims.h"
#include "reports/figure_def.h"
#include "reports/report.h"
#include "reports/report_media.h"
#include "reports/report_plan.h"

namespace gs::reports::detail {

/// Everything the page shows.
struct ReportPage {
  const ReportOptions& options;
  const std::vector<FigureSpec>& specs;  ///< in page order
  const std::vector<ClaimRun>& claim_runs;
  const std::vector<SheetOnlyRun>& sheet_only_runs;
  const nlohmann::json& claims;  ///< compute_claims()
  /// The pose benchmark (report.cpp): {"from_sweeps", "quick", "level", "rows": pose_benchmark_table(),
  /// "sources": [{"controller", "source", "runs", "duration_s"}]}
  const nlohmann::json& pose_benchmark;
  const MediaOutputs& media;
  const std::vector<std::pair<std::string, double>>& stages_s;
  std::size_t simulations = 0;
  double wall_s = 0;
};

/// The page: a header with the run's timings and notes, the figures, the claims and the
/// comparison with the original simulations, the videos, the parameters and seeds with the
/// resolved presets, the discrepancies (reports/discrepancies.toml) and the software versions.
std::string report_html(const ReportPage& page);

}  // namespace gs::reports::detail
