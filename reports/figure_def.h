// SPDX-License-Identifier: MIT
// Figure definitions: which runs a figure needs and how their columns become plot series.
//
// Why it exists: the paper's figures are data, not code: a TOML file in
// reports/figures/ names the scenarios, parameter overrides and seeds to run, which trajectory
// columns go on which axes, and the labels and colours (chosen as in the paper). This header
// holds the parsed form; figure_build.h turns it plus run tables into a gs::plot::Figure.
//
// File format (every key is checked: unknown keys, wrong types and dangling references are
// errors naming the file and line):
//
//   [figure]
//   name = "fig2"                 # output files DIR/fig2.{png,svg,pdf,csv}
//   kind = "plot"                 # the default; "sheet": a contact sheet (below)
//   title = "..."                 # optional
//   caption = "..."               # for the report
//   width_pt = 560                # optional; height_pt = 0 means automatic
//   share_x = true                # stacked panels share the x axis
//   quick_duration_s = 8          # --quick: runs last at most this long (default 10 s)
//   quick_seeds = 2               # --quick: at most this many seeds per run (default 2)
//   section = "paper"             # the report page's section: "paper" or "beyond" (default)
//   order = 2                     # place within the section (then by name); the paper's
//                                 # figure number for its figures (default 0)
//
//   [[run]]
//   id = "c58"                    # referenced by series and spans
//   scenario = "door"             # built-in scenario name or TOML path
//   overrides = ["controller.torque.C=0.625", "run.duration_s=30"]
//   seeds = [1, 2, 3]             # or seed_count = 10 (seeds 1..10); default: the scenario's
//
//   [[panel]]
//   x_label = "Time (s)"   y_label = "θ (°)"   x_csv = "t_s"   y_csv = "theta_deg"
//   x_min = 0   x_max = 30   y_min/y_max   legend = "upper-left"   grid = false   title = ""
//     [[panel.series]]
//     run = "c58"   x = "t_s"   y = "tilt_deg"      # columns of the run's table
//     y_scale = 1   y_offset = 0   x_scale = 1   x_offset = 0   # value = column * scale + offset
//     label = "C = 5L/8"   color = "green"   width = 1.5   dash = "solid"
//     kind = "line"                # or "scatter" (marker = "circle", size = 4)
//     band = true                  # with several seeds: mean line and a mean ± sd band
//     band_color = "#00990033"     # default: the line colour at 20 % opacity
//     [[panel.span]]               # shaded where a 0/1 column is 1 (regather periods)
//     run = "c100"   column = "regather"   x = "t_s"   label = "variance control"   color = "..."
//     [[panel.hline]]  /  [[panel.vline]]
//     value = 0   label = "Goal"   color = "green"   width = 1.5   dash = "dashed"
//
// Parameter sweeps: one run per value of a scenario field, plotted as one point per value.
//   [[sweep]]
//   id = "c"   scenario = "door"   parameter = "controller.torque.C"   values = [0.3, 0.5, 1.0]
//   overrides = [...]   seeds / seed_count as for [[run]]
//     [[panel.series]]
//     sweep = "c"   y = "tilt_deg"   stat = "slope"   # x = the parameter value (x_scale, x_offset)
//     from_s = 1.5   to_s = 8           # the time window (t_s) the statistic is taken over
//     threshold = 45                    # for stat = "time_to": first t_s with y >= threshold
//     marker = "circle"                 # points are drawn as a line with markers
// stat: final, mean, max, min, slope (least-squares dy/dt_s), time_to. With several seeds the
// point is the mean over seeds (band = true: ± sample sd).
//
// Contact sheets (Figs. 6, 7, 9): kind = "sheet" in [figure]; frames of the runs at chosen
// times, one row of tiles per [[sheet.row]], one column per time (a GL context is needed to
// render one; reports/sheet_figure.h). [[run]]s as above, each with at most one seed; no
// [[panel]], [[sweep]], width_pt, height_pt, share_x or quick_seeds.
//   [figure]
//   name = "fig7"   kind = "sheet"   title = "..."   caption = "..."   section   order
//   quick_duration_s = 40
//   [sheet]
//   tile_width_px = 640   tile_height_px = 360   # each tile (default 640 x 360)
//   times_s = [0, 12.5]              # explicit times, simulated seconds
//   fractions = [0, 0.5, 1]          # of the run's length (the shortest row's last saved frame)
//   round_s = 1                      # fraction times rounded to a multiple of this (0: exact)
//   target_switches = 2              # the first N jumps (> 5°) of the controller's target
//                                    # angle in the first row's run (Alg. 2's stages); a run with
//                                    # fewer gets k/(N+1) of its length for the missing k-th
//   switch_min_gap = 0.05            # a switch counts when it comes this fraction of the length
//                                    # after the previous one chosen (or t = 0)
//   [[sheet.row]]
//   run = "naive"   label = "naive"  # a [[run]] id; the label prefixes each tile's time
// The times are the union of the three kinds, sorted, equal ones once; at least one is needed.
// Or, instead of the three kinds, the stages of the first row's run itself:
//   frames = "mode-switches"         # the times where trajectory.csv's mode column changes
//   max_frames = 5                   # at most this many columns (>= 2): the first frame, the
//                                    # goal frame (the first row in mode "done", else the run's
//                                    # end) and between them the switches, each at least
//                                    # switch_min_gap of the time to the goal from the others
//                                    # (the first switch into each mode first, then the ones
//                                    # farthest from those chosen), so that the frames differ
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reports/plot/figure.h"

namespace gs::reports {

struct RunSpec {
  std::string id;
  std::string scenario;
  std::vector<std::string> overrides;
  std::vector<unsigned long long> seeds;  ///< empty: one run with the scenario's own seed
  long line = 0;                          ///< where it is defined, for error messages
};

/// A parameter sweep: runs "ID[0]", "ID[1]", ... with PARAMETER set to each value.
struct SweepSpec {
  std::string id, parameter;
  std::vector<double> values;
  std::vector<std::string> run_ids;  ///< the expanded runs, one per value
  long line = 0;
};

struct ColumnRef {
  std::string column;
  double scale = 1, offset = 0;  ///< plotted value = column value * scale + offset
};

enum class SweepStat { final, mean, max, min, slope, time_to };

struct SeriesSpec {
  std::string run;    ///< a [[run]] id, or empty for a sweep series
  std::string sweep;  ///< a [[sweep]] id, or empty
  ColumnRef x, y;     ///< for a sweep series x.column is unused (x = the parameter value)
  SweepStat stat = SweepStat::final;
  double from_s = -1e300, to_s = 1e300, threshold = 0;
  std::string label;
  enum class Kind { line, scatter } kind = Kind::line;
  plot::Stroke stroke;
  plot::Marker marker = plot::Marker::circle;
  double marker_size_pt = 4;
  bool band = false;
  std::optional<plot::Color> band_color;
  long line = 0;
};

struct SpanSpec {
  std::string run;
  std::string column = "regather";
  std::string x = "t_s";
  double x_scale = 1, x_offset = 0;
  std::string label;
  plot::Color color = plot::colors::light_red;
  long line = 0;
};

struct RefLineSpec {
  plot::RefLine::Orientation orientation = plot::RefLine::Orientation::horizontal;
  double value = 0;
  std::string label;
  plot::Stroke stroke{plot::colors::green, 1.5, plot::Dash::dashed};
};

struct PanelSpec {
  std::string title, x_label, y_label, x_csv, y_csv;
  std::optional<double> x_min, x_max, y_min, y_max;
  plot::LegendPosition legend = plot::LegendPosition::upper_right;
  bool grid = false;
  std::vector<SeriesSpec> series;
  std::vector<SpanSpec> spans;
  std::vector<RefLineSpec> ref_lines;
};

/// One row of a contact sheet: a run's frames at the sheet's times.
struct SheetRowSpec {
  std::string run;    ///< a [[run]] id
  std::string label;  ///< prefixes each tile's "t = 12.0 s"; empty: the time alone
  long line = 0;
};

/// The [sheet] table of a kind = "sheet" definition (see the format above).
struct SheetSpec {
  int tile_width_px = 640, tile_height_px = 360;
  std::vector<double> times_s;    ///< explicit times (s)
  std::vector<double> fractions;  ///< of the run's length, in [0, 1]
  double round_s = 0;             ///< fraction times rounded to a multiple of this; 0 = exact
  int target_switches = 0;        ///< the first N switches of the controller's target angle
  double switch_min_gap = 0.05;   ///< fraction of the length between a switch and the time before
  /// frames = "mode-switches": the times come from the first row's mode column (above).
  bool mode_switches = false;
  int max_frames = 5;  ///< with mode_switches: the most columns, first and goal frame included
  std::vector<SheetRowSpec> rows;
  long line = 0;
};

enum class FigureKind { plot, sheet };

struct FigureSpec {
  FigureKind kind = FigureKind::plot;
  std::string name, title, caption;
  double width_pt = 560, height_pt = 0;
  bool share_x = true;
  double quick_duration_s = 10;
  int quick_seeds = 2;
  std::string section = "beyond";  ///< report page section: "paper" or "beyond"
  double order = 0;                ///< place within the section (the paper's figure number)
  std::vector<RunSpec> runs;       ///< [[run]]s and the runs that [[sweep]]s expand into
  std::vector<SweepSpec> sweeps;
  std::vector<PanelSpec> panels;  ///< plots only
  SheetSpec sheet;                ///< sheets only
  std::string source;             ///< file name (or "builtin:NAME") for error messages

  const RunSpec* find_run(const std::string& id) const;
  const SweepSpec* find_sweep(const std::string& id) const;
};

/// Parses a figure definition (a plot or a contact sheet). Throws gs::Error "SOURCE:LINE: field
/// 'KEY': message" for TOML syntax errors, unknown keys, keys of the other kind, wrong types,
/// bad colours and values, unknown runs and unknown columns (columns are checked against
/// run_table_columns()).
FigureSpec parse_figure_spec(const std::string& toml_text, const std::string& source);

/// Reads and parses a figure definition file.
FigureSpec load_figure_spec_file(const std::string& path);

struct BuiltinFigure {
  const char* name;
  const char* toml;
};
/// The definitions in reports/figures/*.toml, embedded at build time.
const std::vector<BuiltinFigure>& builtin_figures();

/// A built-in figure by name, or a definition file by path (anything with a '/' or ending in
/// ".toml"). Throws gs::Error listing the built-in names when NAME is unknown.
FigureSpec load_figure_spec(const std::string& name_or_path);

}  // namespace gs::reports
