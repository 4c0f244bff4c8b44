// SPDX-License-Identifier: MIT
#include "reports/plot/figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/csv.h"
#include "core/error.h"
#include "reports/plot/utf8.h"

namespace gs::plot {

LineSeries& Panel::add_line(std::string label, std::vector<double> x, std::vector<double> y, Stroke stroke) {
  lines.push_back({std::move(label), std::move(x), std::move(y), stroke});
  return lines.back();
}

ScatterSeries& Panel::add_scatter(std::string label, std::vector<double> x, std::vector<double> y, Color color,
                                  Marker marker) {
  scatters.push_back({std::move(label), std::move(x), std::move(y), color, marker});
  return scatters.back();
}

Band& Panel::add_band(std::string label, std::vector<double> x, std::vector<double> lower, std::vector<double> upper,
                      Color color) {
  bands.push_back({std::move(label), std::move(x), std::move(lower), std::move(upper), color});
  return bands.back();
}

Span& Panel::add_span(double x0, double x1, std::string label, Color color) {
  spans.push_back({x0, x1, std::move(label), color});
  return spans.back();
}

RefLine& Panel::add_hline(double y, std::string label, Stroke stroke) {
  ref_lines.push_back({RefLine::Orientation::horizontal, y, std::move(label), stroke});
  return ref_lines.back();
}

RefLine& Panel::add_vline(double x, std::string label, Stroke stroke) {
  ref_lines.push_back({RefLine::Orientation::vertical, x, std::move(label), stroke});
  return ref_lines.back();
}

Panel& Figure::add_panel() {
  panels.emplace_back();
  return panels.back();
}

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string trim(std::string_view s) {
  std::size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Color parse_color(std::string_view text) {
  const std::string t = lower(trim(text));
  struct Named {
    const char* name;
    Color color;
  };
  static constexpr Named kNamed[] = {
      {"black", colors::black},         {"white", colors::white},   {"red", colors::red},
      {"green", colors::green},         {"blue", colors::blue},     {"cyan", colors::cyan},
      {"magenta", colors::magenta},     {"yellow", {1, 0.85, 0}},   {"gray", colors::gray},
      {"grey", colors::gray},           {"orange", colors::orange}, {"matlab-blue", colors::matlab_blue},
      {"light-red", colors::light_red},
  };
  for (const auto& n : kNamed)
    if (t == n.name) return n.color;
  if (!t.empty() && t[0] == '#' && (t.size() == 7 || t.size() == 9)) {
    double c[4] = {0, 0, 0, 1};
    bool ok = true;
    for (std::size_t i = 0; i + 1 < t.size(); i += 2) {
      int hi = hex_digit(t[i + 1]), lo = i + 2 < t.size() ? hex_digit(t[i + 2]) : -1;
      if (hi < 0 || lo < 0) ok = false;
      else c[i / 2] = (hi * 16 + lo) / 255.0;
    }
    if (ok) return {c[0], c[1], c[2], c[3]};
  }
  if (t.find(',') != std::string::npos) {
    std::vector<double> v;
    std::size_t start = 0;
    bool ok = true;
    while (ok) {
      std::size_t comma = t.find(',', start);
      double d;
      std::string cell =
          trim(std::string_view(t).substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (!parse_double(cell, d) || d < 0 || d > 1) ok = false;
      else v.push_back(d);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (ok && (v.size() == 3 || v.size() == 4)) return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
  }
  throw Error(fmt::format("colour '{}' is not a colour name, '#rrggbb[aa]' or 'r,g,b[,a]' with components in [0, 1]",
                          std::string(text)));
}

Dash parse_dash(std::string_view text) {
  const std::string t = lower(trim(text));
  if (t == "solid") return Dash::solid;
  if (t == "dashed") return Dash::dashed;
  if (t == "dotted") return Dash::dotted;
  if (t == "dash-dot" || t == "dashdot") return Dash::dash_dot;
  throw Error(fmt::format("dash '{}' is not one of solid, dashed, dotted, dash-dot", std::string(text)));
}

Marker parse_marker(std::string_view text) {
  const std::string t = lower(trim(text));
  if (t == "circle") return Marker::circle;
  if (t == "square") return Marker::square;
  if (t == "triangle") return Marker::triangle;
  if (t == "cross") return Marker::cross;
  if (t == "plus") return Marker::plus;
  throw Error(fmt::format("marker '{}' is not one of circle, square, triangle, cross, plus", std::string(text)));
}

LegendPosition parse_legend_position(std::string_view text) {
  const std::string t = lower(trim(text));
  if (t == "none") return LegendPosition::none;
  if (t == "upper-right") return LegendPosition::upper_right;
  if (t == "upper-left") return LegendPosition::upper_left;
  if (t == "lower-right") return LegendPosition::lower_right;
  if (t == "lower-left") return LegendPosition::lower_left;
  throw Error(fmt::format("legend position '{}' is not one of none, upper-right, upper-left, lower-right, lower-left",
                          std::string(text)));
}

namespace {

class Checker {
 public:
  explicit Checker(const Figure& f) : fig_(f) {}

  void run() {
    if (fig_.panels.empty()) throw Error(where() + "figure has no panels");
    text(fig_.title, "title");
    const FigureStyle& s = fig_.style;
    positive(s.width_pt, "style width_pt");
    if (s.height_pt != 0) positive(s.height_pt, "style height_pt");
    positive(s.font_size_pt, "style font_size_pt");
    positive(s.png_scale, "style png_scale");
    colour(s.background, "style background");
    for (std::size_t p = 0; p < fig_.panels.size(); ++p) panel(p);
    if (fig_.share_x) {
      std::optional<double> mn, mx;
      for (const Panel& pn : fig_.panels) {
        if (pn.x.min) {
          if (mn && *mn != *pn.x.min) throw Error(where() + "panels share the x axis but fix different x minima");
          mn = pn.x.min;
        }
        if (pn.x.max) {
          if (mx && *mx != *pn.x.max) throw Error(where() + "panels share the x axis but fix different x maxima");
          mx = pn.x.max;
        }
      }
      if (mn && mx && !(*mn < *mx))
        throw Error(where() + fmt::format("shared x axis: fixed limits [{}, {}] are inverted or empty", *mn, *mx));
    }
  }

 private:
  std::string where() const {
    std::string w = "plot";
    if (!fig_.title.empty()) w += " '" + fig_.title + "'";
    if (panel_ >= 0) {
      const Panel& p = fig_.panels[static_cast<std::size_t>(panel_)];
      w += fmt::format(", panel {}", panel_ + 1);
      const std::string& name = !p.title.empty() ? p.title : p.y.label;
      if (!name.empty()) w += " ('" + name + "')";
    }
    if (!item_.empty()) w += ", " + item_;
    return w + ": ";
  }

  void text(const std::string& s, const char* what) {
    if (!decode_utf8(s)) throw Error(where() + what + " is not valid UTF-8");
  }
  void positive(double v, const char* what) {
    if (!std::isfinite(v) || v <= 0) throw Error(where() + fmt::format("{} must be positive, got {}", what, v));
  }
  void colour(const Color& c, const char* what) {
    for (double v : {c.r, c.g, c.b, c.a})
      if (!(v >= 0 && v <= 1)) throw Error(where() + fmt::format("{} has a component {} outside [0, 1]", what, v));
  }
  void finite(double v, const std::string& what) {
    if (!std::isfinite(v)) throw Error(where() + fmt::format("{} is {}", what, std::isnan(v) ? "NaN" : "infinite"));
  }
  void values(const std::vector<double>& v, const char* name) {
    for (std::size_t i = 0; i < v.size(); ++i) finite(v[i], fmt::format("{}[{}]", name, i));
  }
  void pair(const std::vector<double>& x, const std::vector<double>& y, const char* yname) {
    if (x.empty()) throw Error(where() + "series is empty");
    if (x.size() != y.size())
      throw Error(where() + fmt::format("x has {} values but {} has {}", x.size(), yname, y.size()));
    values(x, "x");
    values(y, yname);
  }
  void axis(const Axis& a, const char* name) {
    text(a.label, name);
    if (a.min) finite(*a.min, fmt::format("{}-axis min", name));
    if (a.max) finite(*a.max, fmt::format("{}-axis max", name));
    if (a.min && a.max && !(*a.min < *a.max))
      throw Error(where() +
                  fmt::format("{}-axis fixed limits [{}, {}] are inverted or empty (min must be less than max)", name,
                              *a.min, *a.max));
  }
  static std::string named(const char* kind, const std::string& label, std::size_t i) {
    return label.empty() ? fmt::format("{} {}", kind, i + 1) : fmt::format("{} '{}'", kind, label);
  }

  void panel(std::size_t p) {
    panel_ = static_cast<int>(p);
    item_.clear();
    const Panel& pn = fig_.panels[p];
    text(pn.title, "title");
    axis(pn.x, "x");
    axis(pn.y, "y");
    for (std::size_t i = 0; i < pn.lines.size(); ++i) {
      const LineSeries& s = pn.lines[i];
      item_ = named("line", s.label, i);
      text(s.label, "label");
      pair(s.x, s.y, "y");
      positive(s.stroke.width_pt, "stroke width_pt");
      colour(s.stroke.color, "colour");
      if (s.markers) positive(s.marker_size_pt, "marker size_pt");
    }
    for (std::size_t i = 0; i < pn.scatters.size(); ++i) {
      const ScatterSeries& s = pn.scatters[i];
      item_ = named("scatter", s.label, i);
      text(s.label, "label");
      pair(s.x, s.y, "y");
      positive(s.size_pt, "marker size_pt");
      colour(s.color, "colour");
    }
    for (std::size_t i = 0; i < pn.bands.size(); ++i) {
      const Band& b = pn.bands[i];
      item_ = named("band", b.label, i);
      text(b.label, "label");
      pair(b.x, b.lower, "lower");
      pair(b.x, b.upper, "upper");
      for (std::size_t k = 0; k < b.x.size(); ++k)
        if (b.lower[k] > b.upper[k])
          throw Error(where() + fmt::format("lower[{}] = {} is above upper[{}] = {}", k, b.lower[k], k, b.upper[k]));
      colour(b.color, "colour");
    }
    for (std::size_t i = 0; i < pn.spans.size(); ++i) {
      const Span& s = pn.spans[i];
      item_ = named("span", s.label, i);
      text(s.label, "label");
      finite(s.x0, "x0");
      finite(s.x1, "x1");
      if (!(s.x0 < s.x1)) throw Error(where() + fmt::format("x0 = {} must be less than x1 = {}", s.x0, s.x1));
      colour(s.color, "colour");
    }
    for (std::size_t i = 0; i < pn.ref_lines.size(); ++i) {
      const RefLine& r = pn.ref_lines[i];
      item_ = named("reference line", r.label, i);
      text(r.label, "label");
      finite(r.value, "value");
      positive(r.stroke.width_pt, "stroke width_pt");
      colour(r.stroke.color, "colour");
    }
    item_.clear();
    if (pn.lines.empty() && pn.scatters.empty() && pn.bands.empty() && pn.ref_lines.empty() &&
        !(pn.x.min && pn.x.max && pn.y.min && pn.y.max) && pn.spans.empty())
      throw Error(where() + "panel has no data and no fixed limits");
  }

  const Figure& fig_;
  int panel_ = -1;
  std::string item_;
};

}  // namespace

void validate(const Figure& figure) { Checker(figure).run(); }

}  // namespace gs::plot
