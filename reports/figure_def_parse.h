// SPDX-License-Identifier: MIT
// The parts of parse_figure_spec() (figure_def.h), one file each: figure_def.cpp reads the
// [figure] table, the [[run]]s and the [[sweep]]s, then hands a plot's [[panel]]s to
// figure_def_panels.cpp or a contact sheet's [sheet] to figure_def_sheet.cpp. Internal to the
// reports module.
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "reports/figure_def.h"
#include "reports/toml_reader.h"

namespace gs::reports::detail {

/// Fails unless id names a [[run]] of f (or a run that a [[sweep]] expanded into); the error
/// names p + "run".
void check_run(const TomlReader& r, const FigureSpec& f, const toml::table& t, const std::string& p,
               const std::string& id);

/// The [[panel]]s of a plot definition, into f.panels (f.runs and f.sweeps already read).
void parse_panels(const TomlReader& r, const toml::table& doc, FigureSpec& f);

/// The [sheet] table of a contact sheet, into f.sheet; `runs` are the [[run]] tables, for the
/// error on a run that is on no row.
void parse_sheet(const TomlReader& r, const toml::table& doc, const std::vector<const toml::table*>& runs,
                 FigureSpec& f);

}  // namespace gs::reports::detail
