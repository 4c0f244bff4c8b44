// SPDX-License-Identifier: MIT
#include "reports/plot/render.h"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/html.h"
#include "reports/plot/utf8.h"

namespace gs::plot {

Format format_for_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return Format::png;
  if (ext == ".svg") return Format::svg;
  if (ext == ".pdf") return Format::pdf;
  throw Error(fmt::format("{}: cannot tell the plot format from the extension (use .png, .svg or .pdf)", path));
}

namespace {

// ---------------------------------------------------------------------------------------------
// RAII for cairo objects.
struct CairoDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  void operator()(cairo_font_face_t* f) const { cairo_font_face_destroy(f); }
};
using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;
using FontFacePtr = std::unique_ptr<cairo_font_face_t, CairoDeleter>;

void check(cairo_status_t st, const char* what) {
  if (st != CAIRO_STATUS_SUCCESS) throw Error(fmt::format("plot: {}: cairo: {}", what, cairo_status_to_string(st)));
}

// ---------------------------------------------------------------------------------------------
// The font: one TrueType file, opened with FreeType and handed to cairo as a font face. The
// FreeType library and face are owned by the cairo font face (released by its user-data
// destructor), because cairo may keep the face in its font cache after we drop our reference.
struct FtOwner {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
};
const cairo_user_data_key_t kFtOwnerKey{};

void destroy_ft_owner(void* p) {
  auto* o = static_cast<FtOwner*>(p);
  if (o->face) FT_Done_Face(o->face);
  if (o->library) FT_Done_FreeType(o->library);
  delete o;
}

class Font {
 public:
  explicit Font(const std::string& path) {
    auto owner = std::make_unique<FtOwner>();
    if (FT_Init_FreeType(&owner->library) != 0) throw Error("plot: cannot initialise FreeType");
    if (FT_New_Face(owner->library, path.c_str(), 0, &owner->face) != 0) {
      FT_Done_FreeType(owner->library);
      throw Error(fmt::format("plot: cannot load the font '{}' (Debian package fonts-dejavu-core)", path));
    }
    face_ = owner->face;
    // No hinting: glyph outlines and advances are exact and independent of the output scale.
    cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(owner->face, FT_LOAD_NO_HINTING);
    check(cairo_font_face_status(cf), "font face");
    cairo_status_t st = cairo_font_face_set_user_data(cf, &kFtOwnerKey, owner.get(), destroy_ft_owner);
    if (st != CAIRO_STATUS_SUCCESS) {
      cairo_font_face_destroy(cf);
      destroy_ft_owner(owner.release());
      check(st, "font face user data");
    }
    owner.release();
    cairo_ = FontFacePtr(cf);
  }
  cairo_font_face_t* face() const { return cairo_.get(); }
  /// Throws if `text` has a character the font has no glyph for.
  void require_glyphs(const std::string& text, const std::string& what) const {
    auto cps = decode_utf8(text);
    if (!cps) throw Error(fmt::format("plot: {} '{}' is not valid UTF-8", what, text));
    for (std::uint32_t cp : *cps)
      if (cp >= 0x20 && FT_Get_Char_Index(face_, cp) == 0)
        throw Error(fmt::format("plot: {} '{}' has the character U+{:04X}, which the font lacks", what, text, cp));
  }

 private:
  FT_Face face_ = nullptr;
  FontFacePtr cairo_;
};

void set_font(cairo_t* cr, const Font& font, double size_pt) {
  cairo_set_font_face(cr, font.face());
  cairo_set_font_size(cr, size_pt);
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, o);
  cairo_font_options_destroy(o);
}

double text_width(cairo_t* cr, const std::string& s) {
  if (s.empty()) return 0;
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// ---------------------------------------------------------------------------------------------
// Sizes (points) of the page furniture.
struct Metrics {
  double fs, label_fs, title_fs;
  double pad = 8, tick_len = 4, tick_gap = 3, panel_gap = 18, legend_inset = 6;
  explicit Metrics(double font_size) : fs(font_size), label_fs(font_size + 1), title_fs(font_size + 2) {}
  double line(double size) const { return size * 1.25; }
};

struct DataRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const std::vector<double>& v) {
    for (double d : v) add(d);
  }
  bool empty() const { return lo > hi; }
};

DataRange x_range(const Panel& p) {
  DataRange r;
  for (const auto& s : p.lines) r.add(s.x);
  for (const auto& s : p.scatters) r.add(s.x);
  for (const auto& b : p.bands) r.add(b.x);
  for (const auto& l : p.ref_lines)
    if (l.orientation == RefLine::Orientation::vertical) r.add(l.value);
  if (r.empty())
    for (const auto& s : p.spans) {
      r.add(s.x0);
      r.add(s.x1);
    }
  return r;
}

DataRange y_range(const Panel& p) {
  DataRange r;
  for (const auto& s : p.lines) r.add(s.y);
  for (const auto& s : p.scatters) r.add(s.y);
  for (const auto& b : p.bands) {
    r.add(b.lower);
    r.add(b.upper);
  }
  for (const auto& l : p.ref_lines)
    if (l.orientation == RefLine::Orientation::horizontal) r.add(l.value);
  return r;
}

// Limits from fixed ends and the data; a free end is widened to a tick, a fixed end is kept.
Limits resolve(std::optional<double> fmin, std::optional<double> fmax, DataRange data, int max_ticks) {
  if (fmin && fmax) return {*fmin, *fmax};
  if (data.empty()) data = {0, 1};
  double lo = fmin ? *fmin : data.lo, hi = fmax ? *fmax : data.hi;
  if (!(lo < hi)) {
    if (fmin) hi = lo + (lo == 0 ? 1.0 : 0.1 * std::fabs(lo));
    else if (fmax) lo = hi - (hi == 0 ? 1.0 : 0.1 * std::fabs(hi));
  }
  Limits l = auto_limits(lo, hi, max_ticks);
  if (fmin) l.lo = *fmin;
  if (fmax) l.hi = *fmax;
  return l;
}

int ticks_for_length(double len_pt, double spacing_pt) {
  return std::clamp(static_cast<int>(len_pt / spacing_pt) + 1, 3, 11);
}

std::vector<std::string> tick_labels(const Ticks& t) {
  std::vector<std::string> out;
  for (double v : t.values) out.push_back(tick_label(v, t.decimals));
  return out;
}

// Every text the figure draws, with what it is, for the glyph check.
void check_texts(const Figure& f, const Font& font) {
  font.require_glyphs(f.title, "figure title");
  for (const Panel& p : f.panels) {
    font.require_glyphs(p.title, "panel title");
    font.require_glyphs(p.x.label, "x-axis label");
    font.require_glyphs(p.y.label, "y-axis label");
    for (const auto& s : p.lines) font.require_glyphs(s.label, "legend label");
    for (const auto& s : p.scatters) font.require_glyphs(s.label, "legend label");
    for (const auto& s : p.bands) font.require_glyphs(s.label, "legend label");
    for (const auto& s : p.spans) font.require_glyphs(s.label, "legend label");
    for (const auto& s : p.ref_lines) font.require_glyphs(s.label, "legend label");
  }
  font.require_glyphs("0123456789.\u2212", "tick label");
}

// ---------------------------------------------------------------------------------------------
// Text positions recorded for the SVG text layer.
struct TextItem {
  std::string text;
  double x, y, size, angle_deg;
  const char* anchor;  // "start", "middle", "end"
};

struct LegendEntry {
  enum class Kind { line, marker, fill } kind;
  std::string label;
  Stroke stroke;
  Color color;
  Marker marker = Marker::circle;
  bool with_marker = false;  ///< a line sample with a marker in its middle
};

class Painter {
 public:
  Painter(const Figure& f) : fig_(f), m_(f.style.font_size_pt) {
    validate(f);
    font_ = std::make_unique<Font>(f.style.font_path);
    check_texts(f, *font_);
    layout_ = compute();
  }

  const Layout& layout() const { return layout_; }
  const std::vector<TextItem>& texts() const { return texts_; }

  void draw(cairo_t* cr) {
    texts_.clear();
    const FigureStyle& s = fig_.style;
    set_rgb(cr, s.background);
    cairo_paint(cr);
    set_font(cr, *font_, m_.fs);
    if (!fig_.title.empty())
      text(cr, fig_.title, layout_.width_pt / 2, m_.pad + m_.title_fs * 0.8, m_.title_fs, 0, "middle");
    const std::size_t n = fig_.panels.size();
    for (std::size_t i = 0; i < n; ++i) draw_panel(cr, fig_.panels[i], layout_.panels[i], i + 1 == n || !fig_.share_x);
    check(cairo_status(cr), "drawing");
  }

 private:
  // ----- layout -----------------------------------------------------------------------------
  Layout compute() {
    const FigureStyle& s = fig_.style;
    const std::size_t n = fig_.panels.size();
    Layout L;
    L.width_pt = s.width_pt;
    L.height_pt = s.height_pt > 0 ? s.height_pt : (n == 1 ? 380.0 : 60.0 + 190.0 * static_cast<double>(n));

    SurfacePtr surf(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
    CairoPtr cr(cairo_create(surf.get()));
    set_font(cr.get(), *font_, m_.fs);

    // Vertical: figure title, then per panel its title, the box, x tick labels and x label.
    const bool shared = fig_.share_x && n > 1;
    double top = m_.pad + (fig_.title.empty() ? 0 : m_.line(m_.title_fs) + 4);
    double fixed = top + m_.pad;
    std::vector<double> above(n), below(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Panel& p = fig_.panels[i];
      bool bottom = !shared || i + 1 == n;
      above[i] = p.title.empty() ? 0 : m_.line(m_.title_fs) + 2;
      below[i] = bottom ? m_.tick_gap + m_.line(m_.fs) : 0;
      if (bottom && !x_label(i).empty()) below[i] += m_.line(m_.label_fs) + 2;
      fixed += above[i] + below[i] + (i + 1 < n ? m_.panel_gap : 0);
    }
    const double plot_h = (L.height_pt - fixed) / static_cast<double>(n);
    if (plot_h < 20)
      throw Error(fmt::format("plot: figure height {} pt leaves no room for {} panel(s)", L.height_pt, n));

    // y limits and ticks, then the left margin from the widest y tick label.
    L.panels.resize(n);
    double y_cursor = top;
    double max_label_w = 0;
    bool any_ylabel = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Panel& p = fig_.panels[i];
      PanelLayout& pl = L.panels[i];
      y_cursor += above[i];
      pl.plot.y = y_cursor;
      pl.plot.h = plot_h;
      y_cursor += plot_h + below[i] + m_.panel_gap;
      int yt = ticks_for_length(plot_h, 36);
      pl.y = resolve(p.y.min, p.y.max, y_range(p), yt);
      pl.y_ticks = nice_ticks(pl.y.lo, pl.y.hi, yt);
      for (const auto& lbl : tick_labels(pl.y_ticks)) max_label_w = std::max(max_label_w, text_width(cr.get(), lbl));
      any_ylabel = any_ylabel || !p.y.label.empty();
      pl.x_tick_labels = !shared || i + 1 == n;
    }
    const double left = m_.pad + (any_ylabel ? m_.line(m_.label_fs) + 4 : 0) + max_label_w + m_.tick_gap;
    const double right = m_.pad + 8;
    const double plot_w = L.width_pt - left - right;
    if (plot_w < 20) throw Error(fmt::format("plot: figure width {} pt leaves no room for the axes", L.width_pt));

    // x limits and ticks; fewer ticks while their labels would overlap.
    DataRange shared_range;
    std::optional<double> shared_min, shared_max;
    if (shared)
      for (const Panel& p : fig_.panels) {
        DataRange r = x_range(p);
        if (!r.empty()) {
          shared_range.add(r.lo);
          shared_range.add(r.hi);
        }
        if (p.x.min) shared_min = p.x.min;
        if (p.x.max) shared_max = p.x.max;
      }
    for (std::size_t i = 0; i < n; ++i) {
      const Panel& p = fig_.panels[i];
      PanelLayout& pl = L.panels[i];
      pl.plot.x = left;
      pl.plot.w = plot_w;
      for (int xt = ticks_for_length(plot_w, 70); xt >= 2; --xt) {
        pl.x = shared ? resolve(shared_min, shared_max, shared_range, xt) : resolve(p.x.min, p.x.max, x_range(p), xt);
        pl.x_ticks = nice_ticks(pl.x.lo, pl.x.hi, xt);
        double widest = 0;
        for (const auto& lbl : tick_labels(pl.x_ticks)) widest = std::max(widest, text_width(cr.get(), lbl));
        double spacing = pl.x_ticks.step / (pl.x.hi - pl.x.lo) * plot_w;
        if (widest + 8 <= spacing || pl.x_ticks.values.size() <= 2) break;
      }
    }
    check(cairo_status(cr.get()), "layout");
    return L;
  }

  std::string x_label(std::size_t i) const {
    if (!fig_.share_x || fig_.panels.size() == 1) return fig_.panels[i].x.label;
    for (std::size_t k = fig_.panels.size(); k-- > 0;)
      if (!fig_.panels[k].x.label.empty()) return fig_.panels[k].x.label;
    return {};
  }

  // ----- drawing ----------------------------------------------------------------------------
  static void set_rgb(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

  static void set_stroke(cairo_t* cr, const Stroke& s) {
    set_rgb(cr, s.color);
    cairo_set_line_width(cr, s.width_pt);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    const double w = std::max(1.0, s.width_pt);
    switch (s.dash) {
      case Dash::solid:
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        break;
      case Dash::dashed: {
        const double d[] = {4 * w, 2.5 * w};
        cairo_set_dash(cr, d, 2, 0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        break;
      }
      case Dash::dotted: {
        const double d[] = {0, 2.5 * w};
        cairo_set_dash(cr, d, 2, 0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        break;
      }
      case Dash::dash_dot: {
        const double d[] = {6 * w, 2 * w, 1.2 * w, 2 * w};
        cairo_set_dash(cr, d, 4, 0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        break;
      }
    }
  }

  // Draws `s` with its anchor point at (x, y) on the baseline, rotated by angle_deg
  // (counter-clockwise on the page), and records it for the SVG text layer.
  void text(cairo_t* cr, const std::string& s, double x, double y, double size, double angle_deg, const char* anchor) {
    if (s.empty()) return;
    cairo_set_font_size(cr, size);
    double w = text_width(cr, s);
    double dx = anchor[0] == 'm' ? -w / 2 : anchor[0] == 'e' ? -w : 0;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -angle_deg * std::numbers::pi / 180);
    cairo_move_to(cr, dx, 0);
    cairo_show_text(cr, s.c_str());
    cairo_restore(cr);
    texts_.push_back({s, x, y, size, angle_deg, anchor});
  }

  static void marker_path(cairo_t* cr, Marker m, double x, double y, double d) {
    const double r = d / 2;
    switch (m) {
      case Marker::circle:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi);
        break;
      case Marker::square:
        cairo_rectangle(cr, x - r, y - r, d, d);
        break;
      case Marker::triangle:
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x + r * 0.866, y + r * 0.5);
        cairo_line_to(cr, x - r * 0.866, y + r * 0.5);
        cairo_close_path(cr);
        break;
      case Marker::cross:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x - r, y + r);
        cairo_line_to(cr, x + r, y - r);
        break;
      case Marker::plus:
        cairo_move_to(cr, x - r, y);
        cairo_line_to(cr, x + r, y);
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x, y + r);
        break;
    }
  }

  static void paint_marker(cairo_t* cr, Marker m, double x, double y, double d, const Color& c) {
    set_rgb(cr, c);
    cairo_set_dash(cr, nullptr, 0, 0);
    marker_path(cr, m, x, y, d);
    if (m == Marker::cross || m == Marker::plus) {
      cairo_set_line_width(cr, std::max(1.0, d / 5));
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }

  void draw_panel(cairo_t* cr, const Panel& p, const PanelLayout& pl, bool bottom) {
    const Rect& r = pl.plot;
    auto X = [&](double v) { return pl.page_x(v); };
    auto Y = [&](double v) { return pl.page_y(v); };

    // Data area, clipped to the box.
    cairo_save(cr);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    cairo_clip(cr);
    for (const Span& s : p.spans) {
      set_rgb(cr, s.color);
      double a = std::clamp(X(s.x0), r.x - 1, r.x + r.w + 1), b = std::clamp(X(s.x1), r.x - 1, r.x + r.w + 1);
      cairo_rectangle(cr, a, r.y, b - a, r.h);
      cairo_fill(cr);
    }
    if (p.grid) {
      cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
      cairo_set_line_width(cr, 0.5);
      cairo_set_dash(cr, nullptr, 0, 0);
      for (double v : pl.x_ticks.values) {
        cairo_move_to(cr, X(v), r.y);
        cairo_line_to(cr, X(v), r.y + r.h);
      }
      for (double v : pl.y_ticks.values) {
        cairo_move_to(cr, r.x, Y(v));
        cairo_line_to(cr, r.x + r.w, Y(v));
      }
      cairo_stroke(cr);
    }
    for (const Band& b : p.bands) {
      set_rgb(cr, b.color);
      cairo_move_to(cr, X(b.x[0]), Y(b.upper[0]));
      for (std::size_t k = 1; k < b.x.size(); ++k) cairo_line_to(cr, X(b.x[k]), Y(b.upper[k]));
      for (std::size_t k = b.x.size(); k-- > 0;) cairo_line_to(cr, X(b.x[k]), Y(b.lower[k]));
      cairo_close_path(cr);
      cairo_fill(cr);
    }
    for (const RefLine& l : p.ref_lines) {
      set_stroke(cr, l.stroke);
      if (l.orientation == RefLine::Orientation::horizontal) {
        cairo_move_to(cr, r.x, Y(l.value));
        cairo_line_to(cr, r.x + r.w, Y(l.value));
      } else {
        cairo_move_to(cr, X(l.value), r.y);
        cairo_line_to(cr, X(l.value), r.y + r.h);
      }
      cairo_stroke(cr);
    }
    for (const LineSeries& s : p.lines) {
      set_stroke(cr, s.stroke);
      cairo_move_to(cr, X(s.x[0]), Y(s.y[0]));
      for (std::size_t k = 1; k < s.x.size(); ++k) cairo_line_to(cr, X(s.x[k]), Y(s.y[k]));
      if (s.x.size() == 1) cairo_close_path(cr);  // a single point draws as a dot (round cap)
      cairo_stroke(cr);
    }
    cairo_restore(cr);

    // Markers are not clipped by the box, so a point on a limit shows whole; points outside the
    // limits are left out.
    auto inside = [&](double x, double y) {
      const double ex = 1e-9 * (pl.x.hi - pl.x.lo), ey = 1e-9 * (pl.y.hi - pl.y.lo);
      return x >= pl.x.lo - ex && x <= pl.x.hi + ex && y >= pl.y.lo - ey && y <= pl.y.hi + ey;
    };
    for (const LineSeries& s : p.lines)
      if (s.markers)
        for (std::size_t k = 0; k < s.x.size(); ++k)
          if (inside(s.x[k], s.y[k]))
            paint_marker(cr, s.marker, X(s.x[k]), Y(s.y[k]), s.marker_size_pt, s.stroke.color);
    for (const ScatterSeries& s : p.scatters)
      for (std::size_t k = 0; k < s.x.size(); ++k)
        if (inside(s.x[k], s.y[k])) paint_marker(cr, s.marker, X(s.x[k]), Y(s.y[k]), s.size_pt, s.color);

    // Box and inward ticks.
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    for (double v : pl.x_ticks.values) {
      cairo_move_to(cr, X(v), r.y + r.h);
      cairo_line_to(cr, X(v), r.y + r.h - m_.tick_len);
    }
    for (double v : pl.y_ticks.values) {
      cairo_move_to(cr, r.x, Y(v));
      cairo_line_to(cr, r.x + m_.tick_len, Y(v));
    }
    cairo_stroke(cr);

    // Tick labels, axis labels, title.
    cairo_font_extents_t fe;
    cairo_set_font_size(cr, m_.fs);
    cairo_font_extents(cr, &fe);
    const double mid_digit = fe.ascent * 0.36;  // baseline offset that centres digits on a tick
    for (double v : pl.y_ticks.values)
      text(cr, tick_label(v, pl.y_ticks.decimals), r.x - m_.tick_gap, Y(v) + mid_digit, m_.fs, 0, "end");
    double below = r.y + r.h;
    if (pl.x_tick_labels) {
      for (double v : pl.x_ticks.values)
        text(cr, tick_label(v, pl.x_ticks.decimals), X(v), below + m_.tick_gap + m_.fs * 0.95, m_.fs, 0, "middle");
      below += m_.tick_gap + m_.line(m_.fs);
    }
    if (bottom) {
      std::string xl = fig_.share_x && fig_.panels.size() > 1 ? shared_x_label() : p.x.label;
      text(cr, xl, r.x + r.w / 2, below + m_.label_fs * 1.05, m_.label_fs, 0, "middle");
    }
    text(cr, p.y.label, m_.pad + m_.label_fs * 0.95, r.y + r.h / 2, m_.label_fs, 90, "middle");
    text(cr, p.title, r.x + r.w / 2, r.y - 5, m_.title_fs, 0, "middle");

    draw_legend(cr, p, pl);
  }

  std::string shared_x_label() const {
    for (std::size_t k = fig_.panels.size(); k-- > 0;)
      if (!fig_.panels[k].x.label.empty()) return fig_.panels[k].x.label;
    return {};
  }

  void draw_legend(cairo_t* cr, const Panel& p, const PanelLayout& pl) {
    if (p.legend == LegendPosition::none) return;
    std::vector<LegendEntry> e;
    for (const auto& s : p.lines)
      if (!s.label.empty()) {
        e.push_back({LegendEntry::Kind::line, s.label, s.stroke, s.stroke.color, s.marker});
        e.back().with_marker = s.markers;
      }
    for (const auto& s : p.scatters)
      if (!s.label.empty()) e.push_back({LegendEntry::Kind::marker, s.label, {}, s.color, s.marker});
    for (const auto& b : p.bands)
      if (!b.label.empty() && b.in_legend) e.push_back({LegendEntry::Kind::fill, b.label, {}, b.color, {}});
    for (const auto& l : p.ref_lines)
      if (!l.label.empty()) e.push_back({LegendEntry::Kind::line, l.label, l.stroke, {}, {}});
    std::set<std::string> seen;
    for (const auto& s : p.spans)
      if (!s.label.empty() && seen.insert(s.label).second)
        e.push_back({LegendEntry::Kind::fill, s.label, {}, s.color, {}});
    if (e.empty()) return;

    const double fs = m_.fs * 0.95, row = fs * 1.45, sample = 22, padx = 6, pady = 4;
    cairo_set_font_size(cr, fs);
    double tw = 0;
    for (const auto& x : e) tw = std::max(tw, text_width(cr, x.label));
    const double w = padx + sample + 5 + tw + padx, h = pady * 2 + row * static_cast<double>(e.size());
    const Rect& r = pl.plot;
    const bool right = p.legend == LegendPosition::upper_right || p.legend == LegendPosition::lower_right;
    const bool upper = p.legend == LegendPosition::upper_right || p.legend == LegendPosition::upper_left;
    const double x0 = right ? r.x + r.w - m_.legend_inset - w : r.x + m_.legend_inset;
    const double y0 = upper ? r.y + m_.legend_inset : r.y + r.h - m_.legend_inset - h;

    cairo_rectangle(cr, x0, y0, w, h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 0.6);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < e.size(); ++i) {
      const double cy = y0 + pady + row * (static_cast<double>(i) + 0.5), sx = x0 + padx;
      switch (e[i].kind) {
        case LegendEntry::Kind::line:
          set_stroke(cr, e[i].stroke);
          cairo_move_to(cr, sx, cy);
          cairo_line_to(cr, sx + sample, cy);
          cairo_stroke(cr);
          if (e[i].with_marker) paint_marker(cr, e[i].marker, sx + sample / 2, cy, std::min(fs * 0.7, 7.0), e[i].color);
          break;
        case LegendEntry::Kind::marker:
          paint_marker(cr, e[i].marker, sx + sample / 2, cy, std::min(fs * 0.7, 7.0), e[i].color);
          break;
        case LegendEntry::Kind::fill:
          set_rgb(cr, e[i].color);
          cairo_rectangle(cr, sx, cy - fs * 0.4, sample, fs * 0.8);
          cairo_fill(cr);
          break;
      }
      text(cr, e[i].label, sx + sample + 5, cy + fs * 0.36, fs, 0, "start");
    }
  }

  const Figure& fig_;
  Metrics m_;
  std::unique_ptr<Font> font_;
  Layout layout_;
  std::vector<TextItem> texts_;
};

// ---------------------------------------------------------------------------------------------
cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// cairo numbers SVG surfaces with a process-wide counter ("surface17"); renumber them in order
// of appearance so that the same figure gives the same bytes however many were drawn before.
std::string renumber_svg_surfaces(const std::string& svg) {
  std::string out;
  out.reserve(svg.size());
  std::vector<std::string> seen;
  const std::string key = "surface";
  std::size_t i = 0;
  while (i < svg.size()) {
    std::size_t k = svg.find(key, i);
    if (k == std::string::npos) {
      out.append(svg, i, std::string::npos);
      break;
    }
    std::size_t d = k + key.size(), e = d;
    while (e < svg.size() && std::isdigit(static_cast<unsigned char>(svg[e]))) ++e;
    out.append(svg, i, d - i);
    if (e > d) {
      std::string num = svg.substr(d, e - d);
      auto it = std::find(seen.begin(), seen.end(), num);
      if (it == seen.end()) {
        seen.push_back(num);
        it = seen.end() - 1;
      }
      out += std::to_string(it - seen.begin() + 1);
    }
    i = e;
  }
  return out;
}

std::string add_svg_text_layer(const std::string& svg, const Figure& fig, const std::vector<TextItem>& texts) {
  std::string layer;
  if (!fig.title.empty()) layer += "<title>" + html_escape(fig.title) + "</title>\n";
  layer += "<g id=\"text-layer\" font-family=\"DejaVu Sans\" fill=\"#000000\" fill-opacity=\"0\">\n";
  for (const TextItem& t : texts) {
    layer += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"{:.2f}\" text-anchor=\"{}\"", t.x, t.y, t.size,
                         t.anchor);
    if (t.angle_deg != 0) layer += fmt::format(" transform=\"rotate({:.2f} {:.2f} {:.2f})\"", -t.angle_deg, t.x, t.y);
    layer += ">" + html_escape(t.text) + "</text>\n";
  }
  layer += "</g>\n";
  std::size_t end = svg.rfind("</svg>");
  if (end == std::string::npos) throw Error("plot: cairo produced an SVG without </svg>");
  return svg.substr(0, end) + layer + svg.substr(end);
}

SurfacePtr raster_surface(const Layout& L, double scale, int& w, int& h) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw Error(fmt::format("plot: raster scale must be positive, got {}", scale));
  w = static_cast<int>(std::lround(L.width_pt * scale));
  h = static_cast<int>(std::lround(L.height_pt * scale));
  if (w < 1 || h < 1 || static_cast<double>(w) * h > 400e6)
    throw Error(fmt::format("plot: raster of {}x{} pixels is out of range", w, h));
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
  check(cairo_surface_status(s.get()), "image surface");
  return s;
}

SurfacePtr draw_raster(Painter& painter, double scale) {
  int w, h;
  SurfacePtr surf = raster_surface(painter.layout(), scale, w, h);
  CairoPtr cr(cairo_create(surf.get()));
  cairo_scale(cr.get(), scale, scale);
  painter.draw(cr.get());
  cairo_surface_flush(surf.get());
  return surf;
}

}  // namespace

Layout compute_layout(const Figure& figure) { return Painter(figure).layout(); }

std::string render_bytes(const Figure& figure, Format format) {
  Painter painter(figure);
  const Layout& L = painter.layout();
  std::string out;
  switch (format) {
    case Format::png: {
      SurfacePtr surf = draw_raster(painter, figure.style.png_scale);
      check(cairo_surface_write_to_png_stream(surf.get(), append_to_string, &out), "PNG encoding");
      break;
    }
    case Format::svg: {
      std::string svg;
      {
        SurfacePtr surf(cairo_svg_surface_create_for_stream(append_to_string, &svg, L.width_pt, L.height_pt));
        check(cairo_surface_status(surf.get()), "SVG surface");
        cairo_svg_surface_set_document_unit(surf.get(), CAIRO_SVG_UNIT_PT);
        CairoPtr cr(cairo_create(surf.get()));
        painter.draw(cr.get());
        cr.reset();
        cairo_surface_finish(surf.get());
        check(cairo_surface_status(surf.get()), "SVG output");
      }
      out = add_svg_text_layer(renumber_svg_surfaces(svg), figure, painter.texts());
      break;
    }
    case Format::pdf: {
      SurfacePtr surf(cairo_pdf_surface_create_for_stream(append_to_string, &out, L.width_pt, L.height_pt));
      check(cairo_surface_status(surf.get()), "PDF surface");
      // Pinned dates: without them cairo writes the current time and no two PDFs are equal.
      cairo_pdf_surface_set_metadata(surf.get(), CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
      cairo_pdf_surface_set_metadata(surf.get(), CAIRO_PDF_METADATA_MOD_DATE, "2000-01-01T00:00:00Z");
      if (!figure.title.empty())
        cairo_pdf_surface_set_metadata(surf.get(), CAIRO_PDF_METADATA_TITLE, figure.title.c_str());
      CairoPtr cr(cairo_create(surf.get()));
      painter.draw(cr.get());
      cr.reset();
      cairo_surface_finish(surf.get());
      check(cairo_surface_status(surf.get()), "PDF output");
      break;
    }
  }
  return out;
}

void save(const Figure& figure, const std::string& path) { save(figure, path, format_for_path(path)); }

void save(const Figure& figure, const std::string& path, Format format) {
  std::string bytes = render_bytes(figure, format);  // render fully before touching the file
  write_file_atomic(path, bytes);
}

gs::render::Image render_image(const Figure& figure, double scale) {
  Painter painter(figure);
  SurfacePtr surf = draw_raster(painter, scale);
  gs::render::Image img;
  img.width = cairo_image_surface_get_width(surf.get());
  img.height = cairo_image_surface_get_height(surf.get());
  img.channels = 3;
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  const unsigned char* data = cairo_image_surface_get_data(surf.get());
  const int stride = cairo_image_surface_get_stride(surf.get());
  for (int y = 0; y < img.height; ++y) {
    const auto* src = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    std::uint8_t* dst = img.row(y);
    for (int x = 0; x < img.width; ++x) {
      const std::uint32_t p = src[x];  // CAIRO_FORMAT_RGB24: native-endian 0x00RRGGBB
      dst[3 * x + 0] = static_cast<std::uint8_t>(p >> 16);
      dst[3 * x + 1] = static_cast<std::uint8_t>(p >> 8);
      dst[3 * x + 2] = static_cast<std::uint8_t>(p);
    }
  }
  return img;
}

}  // namespace gs::plot
