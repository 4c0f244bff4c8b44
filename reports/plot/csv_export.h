// SPDX-License-Identifier: MIT
// The numbers a Figure plots, as CSV.
//
// Why it exists: every figure of the report is shipped with the data it shows, so that a
// reader can re-plot or check it without re-running the simulations.
//
// Layout (one column per quantity, UTF-8, RFC 4180 quoting, numbers in shortest round-trip
// form): when every line, scatter and band of the figure has the same x values (the usual
// case: runs sampled at the same times) there is one x column, named by the x axis's CSV name
// ("t_s"); otherwise each series gets its own x column "LABEL: t_s". Each series then has
// "LABEL: theta_deg" (bands: "LABEL: theta_deg lower" and "... upper"), reference lines one
// value "LABEL: theta_deg", spans "LABEL: t_s start" / "LABEL: t_s end". Unlabelled items are
// called "line 2", "band 1", ...; a name used twice gets " (panel N)". Shorter columns end in
// empty cells.
#pragma once

#include <string>

#include "reports/plot/figure.h"

namespace gs::plot {

/// The CSV name of an axis: its csv_name, or its label made into a name ("Time (s)" ->
/// "time_s", "θ (°)" -> "θ_°"; "x" / "y" when the label is empty).
std::string csv_column_name(const Axis& axis, const char* fallback);

/// The CSV text of a figure (validates it first; throws gs::Error).
std::string figure_csv(const Figure& figure);

/// Writes figure_csv() to `path` atomically.
void write_figure_csv(const Figure& figure, const std::string& path);

}  // namespace gs::plot
