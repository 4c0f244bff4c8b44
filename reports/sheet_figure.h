// SPDX-License-Identifier: MIT
// Contact-sheet figures (kind = "sheet" definitions: Figs. 6, 7 and 9): a run's frames at the
// definition's times, one row of tiles per run.
//
// Why it exists: the sheets are figure definitions like the plots, so `globalswarm
// figure fig6` and `globalswarm report` draw them from the same data. sheet_times() is the pure
// part (which times a definition means for the runs at hand); render_sheet() needs a GL context
// (gs::render::Renderer) and runs saved to folders (render::load_run), because tiles are replays
// of the saved robots.csv / trajectory.csv, as `globalswarm render --sheet` draws them.
#pragma once

#include <string>
#include <vector>

#include "reports/figure_def.h"
#include "reports/figure_run.h"
#include "render/image/image.h"
#include "render/renderer.h"
#include "render/run_reader.h"

namespace gs::reports {

/// The times (simulated s) of the sheet's columns: times_s, fractions of the length T (the
/// shortest row's last saved frame; rounded to round_s) and the first target_switches switches
/// of the controller's target angle in rows[0] (a jump of more than 5° between rows that have a
/// target; each switch_min_gap T after the previous one chosen, or after t = 0; a missing k-th
/// switch becomes k/(N+1) T, rounded), sorted, equal times once. With frames = "mode-switches"
/// instead: the first frame, the goal frame (rows[0]'s first row in mode "done", else T) and
/// up to max_frames - 2 of rows[0]'s mode switches between them, each a saved frame's time at
/// least switch_min_gap of the time to the goal from the others (first switches into a new mode
/// first, then those farthest from the frames chosen). rows[i] is the run of sheet.rows[i].
/// Throws gs::Error when a run has no saved frame.
std::vector<double> sheet_times(const SheetSpec& sheet, const std::vector<const render::RunData*>& rows);

/// The sheet: for each row, its run's frames nearest to sheet_times() (tiles of the definition's
/// size without the text band), labelled "<row label>, t = 12.0 s"; one column per time.
render::Image render_sheet(const FigureSpec& spec, const std::vector<const render::RunData*>& rows,
                           render::Renderer& renderer);

/// `globalswarm figure NAME` for a sheet: makes the GL context first (gs::Error "... needs an
/// OpenGL context ..." when none can be had, before any simulation), runs the definition's
/// simulations into the scratch folder DIR/.NAME-runs/ (removed afterwards), writes DIR/NAME.png
/// and returns its path. Throws gs::Error for a definition that is not a sheet.
std::vector<std::string> render_sheet_figure(const FigureSpec& spec, const std::string& out_dir,
                                             const FigureRunOptions& options);

/// Writes a sheet image as DIR/NAME.png (zlib level 6: one image, spend the time on a smaller
/// file) and returns the path.
std::string write_sheet_png(const render::Image& sheet, const std::string& out_dir, const std::string& name);

}  // namespace gs::reports
