// SPDX-License-Identifier: MIT
// The plots of `globalswarm sweep`: each outcome against each varied numeric parameter, the
// mean over the runs at each value with a mean ± sd band (PNG and SVG in DIR/plots/).
//
// Why here: core/sweep writes runs.csv and aggregate.csv and must not depend on cairo, so it
// offers a ResultWriter hook (core/sweep/results.h); this file registers the plot writer from
// gs_reports_cli, so the binary draws plots whenever reports is linked.
//
// With several parameters, the runs are grouped by the values of the other parameters: one
// line and band per group when there are at most kMaxGroups groups, else one line and band
// over all runs at each value (the marginal mean).
#pragma once

#include <string>
#include <vector>

#include "core/sweep/results.h"
#include "reports/plot/figure.h"

namespace gs::reports {

inline constexpr std::size_t kMaxSweepGroups = 6;

/// The figure of output `output` against parameter `parameter`; nullopt-like empty panels
/// (figure.panels.empty()) when there is nothing to draw (a string parameter, a single value,
/// no successful run).
plot::Figure sweep_figure(const sweep::SweepResults& results, std::size_t output, std::size_t parameter);

/// Writes DIR/plots/<output>_vs_<parameter>.png and .svg for every pair; returns the paths.
std::vector<std::string> write_sweep_plots(const sweep::SweepResults& results);

}  // namespace gs::reports
