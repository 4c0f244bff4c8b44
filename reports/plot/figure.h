// SPDX-License-Identifier: MIT
// gs::plot: the data model of a plot, a Figure of vertically stacked Panels.
//
// Why it exists: every figure of the report (Figs. 2-5 and 8, the seed bands, the C sweep) is a
// few line series on axes with labels, a legend, goal lines, shaded regather periods and
// mean ± sd bands. The figure definitions fill these plain structs; render.h draws them with
// cairo (PNG, SVG, PDF, or an in-memory raster) and csv_export.h writes the numbers plotted.
//
// Units: lengths on the page are in points (1/72 inch); data are in whatever unit the axis
// label states ("Time (s)"). Colours are sRGB components in [0, 1].
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gs::plot {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;  ///< each in [0, 1]; a = opacity
};

/// Parses "red", "#rrggbb", "#rrggbbaa" or "r,g,b[,a]" (components in [0, 1]); the named
/// colours are MATLAB's (red, green, blue, cyan, magenta, yellow, black, white) plus gray,
/// orange and "matlab-blue" = (0, 0.447, 0.741). Throws gs::Error naming the text otherwise.
Color parse_color(std::string_view text);

namespace colors {
inline constexpr Color black{0, 0, 0}, white{1, 1, 1}, red{1, 0, 0}, green{0, 0.6, 0}, blue{0, 0, 1},
    cyan{0, 0.75, 0.75}, magenta{1, 0, 1}, gray{0.5, 0.5, 0.5}, orange{1, 0.5, 0}, matlab_blue{0, 0.447, 0.741};
/// The default fill of a Span (regather periods, as the red "variance control" marks of Fig. 2).
inline constexpr Color light_red{1, 0, 0, 0.15};
}  // namespace colors

enum class Dash { solid, dashed, dotted, dash_dot };
/// Parses "solid", "dashed", "dotted", "dash-dot"; throws gs::Error otherwise.
Dash parse_dash(std::string_view text);

struct Stroke {
  Color color = colors::black;
  double width_pt = 1.5;
  Dash dash = Dash::solid;
};

enum class Marker { circle, square, triangle, cross, plus };
/// Parses "circle", "square", "triangle", "cross", "plus"; throws gs::Error otherwise.
Marker parse_marker(std::string_view text);

/// A polyline through (x[i], y[i]) in the given order.
struct LineSeries {
  std::string label;  ///< legend text; empty = not in the legend
  std::vector<double> x, y;
  Stroke stroke;
  bool markers = false;  ///< also a marker (in the stroke colour) at every point
  Marker marker = Marker::circle;
  double marker_size_pt = 5;
};

/// One marker per point.
struct ScatterSeries {
  std::string label;
  std::vector<double> x, y;
  Color color = colors::black;
  Marker marker = Marker::circle;
  double size_pt = 5;  ///< marker diameter
};

/// The area between lower(x) and upper(x), e.g. mean ± sd over seeds. Needs lower <= upper.
struct Band {
  std::string label;
  std::vector<double> x, lower, upper;
  Color color{0, 0, 1, 0.2};
  bool in_legend = true;  ///< false: the label names the band in the CSV only
};

/// A shaded interval x0 <= x <= x1 over the full height of the panel (regather periods).
/// Spans with equal labels share one legend entry.
struct Span {
  double x0 = 0, x1 = 0;
  std::string label;
  Color color = colors::light_red;
};

/// A horizontal (y = value) or vertical (x = value) line across the panel, e.g. a goal angle.
struct RefLine {
  enum class Orientation { horizontal, vertical };
  Orientation orientation = Orientation::horizontal;
  double value = 0;
  std::string label;
  Stroke stroke{colors::green, 1.5, Dash::dashed};
};

struct Axis {
  std::string label;          ///< UTF-8, e.g. "θ (°)", "σ² (m²)"
  std::optional<double> min;  ///< fixed lower limit; unset = from the data, widened to a tick
  std::optional<double> max;  ///< fixed upper limit; unset = from the data, widened to a tick
  /// Column name of this quantity in the CSV ("t_s", "theta_deg"); empty = derived from the
  /// label ("Time (s)" -> "time_s").
  std::string csv_name;
};

enum class LegendPosition { none, upper_right, upper_left, lower_right, lower_left };
/// Parses "none", "upper-right", "upper-left", "lower-right", "lower-left".
LegendPosition parse_legend_position(std::string_view text);

struct Panel {
  std::string title;
  Axis x, y;
  bool grid = false;                                    ///< light grid lines at the ticks
  LegendPosition legend = LegendPosition::upper_right;  ///< drawn only if an item has a label

  std::vector<Span> spans;  // drawn in this order: spans, grid, bands, ref lines, lines, scatters
  std::vector<Band> bands;
  std::vector<RefLine> ref_lines;
  std::vector<LineSeries> lines;
  std::vector<ScatterSeries> scatters;

  LineSeries& add_line(std::string label, std::vector<double> x, std::vector<double> y, Stroke stroke = {});
  ScatterSeries& add_scatter(std::string label, std::vector<double> x, std::vector<double> y,
                             Color color = colors::black, Marker marker = Marker::circle);
  Band& add_band(std::string label, std::vector<double> x, std::vector<double> lower, std::vector<double> upper,
                 Color color = {0, 0, 1, 0.2});
  Span& add_span(double x0, double x1, std::string label = {}, Color color = colors::light_red);
  RefLine& add_hline(double y, std::string label = {}, Stroke stroke = {colors::green, 1.5, Dash::dashed});
  RefLine& add_vline(double x, std::string label = {}, Stroke stroke = {colors::green, 1.5, Dash::dashed});
};

/// Where DejaVu Sans lives on Debian (package fonts-dejavu-core).
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct FigureStyle {
  double width_pt = 560;
  /// 0 = automatic: 380 pt for one panel, 60 + 190 pt per panel for a stack.
  double height_pt = 0;
  double font_size_pt = 10;  ///< tick labels and legend; axis labels +1, titles +2
  Color background = colors::white;
  /// PNG pixels per point when saving PNG (2 = 1120 px wide for the default width).
  double png_scale = 2.0;
  /// The TrueType file of the one font used for all text (loaded with FreeType, not through
  /// fontconfig, so output never depends on which fonts a machine prefers).
  std::string font_path = kDefaultFontPath;
};

struct Figure {
  std::string title;          ///< above the top panel; empty = none
  std::vector<Panel> panels;  ///< top to bottom
  /// Panels share the x axis (Figs. 5 and 8): common limits, x tick labels and label only on
  /// the bottom panel. The label is the bottom panel's; fixed limits must agree where set.
  bool share_x = true;
  FigureStyle style;

  Panel& add_panel();
};

/// Checks a figure for everything that would make a wrong or broken plot: empty figure or
/// series, sizes that differ, NaN or infinite values, inverted or empty fixed limits, a band
/// whose lower curve is above its upper one, non-positive widths, labels that are not valid
/// UTF-8. Throws gs::Error naming the panel and series ("panel 2 ('X (m)'), line 'COM X':
/// y[17] is NaN").
void validate(const Figure& figure);

}  // namespace gs::plot
