// SPDX-License-Identifier: MIT
// Drawing a gs::plot::Figure with cairo: PNG, SVG and PDF files, bytes in memory, or a raster.
//
// Why it exists: the report's figures must be byte-stable so that they can be compared and
// cached: the same Figure gives the same PNG, SVG and PDF bytes on every run (the PDF's
// creation and modification dates are pinned to 2000-01-01, the font is one TrueType file
// loaded through FreeType, SVG surface ids are numbered from 1 in every document). Raster
// output (gs::render::Image) lets tests compare plots by decoded pixels.
//
// Text: all text is drawn in DejaVu Sans (FigureStyle::font_path) with hinting off, so glyph
// positions scale exactly with the output resolution. cairo's SVG backend draws glyphs as
// paths; so that an SVG can be searched and its labels read by tools, each SVG also carries
// every text as a transparent <text> element at the same position (the "text layer").
//
// Files are written atomically (temporary file + rename): an error never leaves half a file.
#pragma once

#include <string>
#include <vector>

#include "render/image/image.h"
#include "reports/plot/figure.h"
#include "reports/plot/ticks.h"

namespace gs::plot {

enum class Format { png, svg, pdf };

/// The format named by a path's extension (.png, .svg, .pdf, any case); throws gs::Error.
Format format_for_path(const std::string& path);

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;  ///< points, origin at the top-left of the page, y down
};

/// Where one panel ended up on the page, and the data-to-page mapping it uses.
struct PanelLayout {
  Rect plot;    ///< the axes box (data area)
  Limits x, y;  ///< resolved axis limits (data units)
  Ticks x_ticks, y_ticks;
  bool x_tick_labels = true;  ///< false on all but the bottom panel of a shared-x stack
  double page_x(double x) const { return plot.x + (x - this->x.lo) / (this->x.hi - this->x.lo) * plot.w; }
  double page_y(double y) const { return plot.y + plot.h - (y - this->y.lo) / (this->y.hi - this->y.lo) * plot.h; }
};

struct Layout {
  double width_pt = 0, height_pt = 0;
  std::vector<PanelLayout> panels;
};

/// Validates the figure, loads the font and lays it out (limits, ticks, boxes). A raster at
/// `scale` pixels per point puts page point (px, py) at pixel (px·scale, py·scale).
Layout compute_layout(const Figure& figure);

/// The encoded file contents. Throws gs::Error on invalid figures or a missing font.
std::string render_bytes(const Figure& figure, Format format);

/// Writes the figure to `path` atomically, in the format of its extension or the given one.
void save(const Figure& figure, const std::string& path);
void save(const Figure& figure, const std::string& path, Format format);

/// Draws into an 8-bit RGB raster (channels = 3, row 0 = top) of
/// round(width_pt·scale) × round(height_pt·scale) pixels.
gs::render::Image render_image(const Figure& figure, double scale = 1.0);

}  // namespace gs::plot
