// SPDX-License-Identifier: MIT
// Turning a figure definition and its run tables into a gs::plot::Figure.
//
// Why it exists: it is the pure half of rendering a figure (no simulation), so that it can be
// tested with made-up tables, and reused by the report with runs shared between figures.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "reports/figure_def.h"
#include "reports/plot/figure.h"
#include "reports/run_table.h"

namespace gs::reports {

/// For each run id, one table per seed, in the order of RunSpec::seeds.
using RunTables = std::map<std::string, std::vector<RunTable>>;

/// Builds the plot. Series over several seeds become their per-row mean (over the common
/// number of rows), with a mean ± sd (sample standard deviation) band when `band` is set.
/// Spans come from the first seed's table. Throws gs::Error naming the definition's file, line
/// and key when a run is missing or a plotted value is NaN or infinite, and for a contact sheet
/// (kind = "sheet": reports/sheet_figure.h draws those).
plot::Figure build_figure(const FigureSpec& spec, const RunTables& tables);

}  // namespace gs::reports
