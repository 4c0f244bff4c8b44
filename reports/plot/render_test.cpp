// SPDX-License-Identifier: MIT
#include "reports/plot/render.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gs::plot {
namespace {

struct Rgb {
  int r, g, b;
};

Rgb at(const gs::render::Image& img, double px, double py) {
  int x = static_cast<int>(std::floor(px)), y = static_cast<int>(std::floor(py));
  EXPECT_TRUE(x >= 0 && y >= 0 && x < img.width && y < img.height) << x << "," << y;
  if (!(x >= 0 && y >= 0 && x < img.width && y < img.height)) return {-1, -1, -1};
  const std::uint8_t* p = img.row(y) + 3 * x;
  return {p[0], p[1], p[2]};
}

::testing::AssertionResult RgbNear(Rgb c, int r, int g, int b, int tol) {
  if (std::abs(c.r - r) <= tol && std::abs(c.g - g) <= tol && std::abs(c.b - b) <= tol)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "pixel (" << c.r << ", " << c.g << ", " << c.b << ") is not (" << r << ", "
                                       << g << ", " << b << ") ± " << tol;
}
#define EXPECT_RGB(c, R, G, B, tol) EXPECT_TRUE(RgbNear((c), (R), (G), (B), (tol)))

// A 400 × 300 pt figure with fixed limits [0, 10] × [0, 10] and no legend.
Figure fixed_box() {
  Figure f;
  f.style.width_pt = 400;
  f.style.height_pt = 300;
  Panel& p = f.add_panel();
  p.x.label = "Time (s)";
  p.y.label = "θ (Degree)";
  p.x.min = 0;
  p.x.max = 10;
  p.y.min = 0;
  p.y.max = 10;
  p.legend = LegendPosition::none;
  return f;
}

TEST(Layout, FixedLimitsAndMapping) {
  Figure f = fixed_box();
  f.panels[0].add_line("", {0, 10}, {5, 5});
  Layout L = compute_layout(f);
  ASSERT_EQ(L.panels.size(), 1u);
  const PanelLayout& p = L.panels[0];
  EXPECT_EQ(L.width_pt, 400);
  EXPECT_EQ(L.height_pt, 300);
  EXPECT_EQ(p.x.lo, 0);
  EXPECT_EQ(p.x.hi, 10);
  EXPECT_DOUBLE_EQ(p.page_x(0), p.plot.x);
  EXPECT_DOUBLE_EQ(p.page_x(10), p.plot.x + p.plot.w);
  EXPECT_DOUBLE_EQ(p.page_y(0), p.plot.y + p.plot.h);  // y up on the page
  EXPECT_DOUBLE_EQ(p.page_y(10), p.plot.y);
  // The box lies inside the page with room for the labels on the left and below.
  EXPECT_GT(p.plot.x, 25);
  EXPECT_GT(p.plot.w, 300);
  EXPECT_LT(p.plot.x + p.plot.w, 400);
  EXPECT_LT(p.plot.y + p.plot.h, 300 - 25);
}

TEST(Layout, AutoLimitsEndOnTicks) {
  Figure f;
  f.add_panel().add_line("C = 5L/8", {0, 10, 20, 30}, {0, 28.6, 52.6, 71.9});
  const PanelLayout p = compute_layout(f).panels[0];
  EXPECT_EQ(p.x.lo, 0);
  EXPECT_EQ(p.x.hi, 30);
  EXPECT_EQ(p.y.lo, 0);
  EXPECT_EQ(p.y.hi, 80);
  EXPECT_EQ(p.y_ticks.values.front(), 0);
  EXPECT_EQ(p.y_ticks.values.back(), 80);
  EXPECT_EQ(p.x_ticks.values.back(), 30);
}

TEST(Raster, LineColourAtMappedPixelsBackgroundElsewhere) {
  Figure f = fixed_box();
  f.panels[0].add_line("", {0, 10}, {5, 5}, {colors::red, 3, Dash::solid});
  f.panels[0].add_line("", {0, 10}, {0, 10}, {colors::blue, 3, Dash::solid});
  const PanelLayout p = compute_layout(f).panels[0];
  gs::render::Image img = render_image(f, 1.0);
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 300);
  ASSERT_EQ(img.channels, 3);
  ASSERT_EQ(img.pixels.size(), 400u * 300u * 3u);
  for (double x : {0.5, 2.0, 3.3, 7.0, 9.5}) {
    EXPECT_RGB(at(img, p.page_x(x), p.page_y(5)), 255, 0, 0, 0) << "red line at x=" << x;
    Rgb d = at(img, p.page_x(x), p.page_y(x));
    EXPECT_GT(d.b, 200) << "blue line at x=" << x;
    EXPECT_LT(d.r, 60);
    EXPECT_LT(d.g, 60);
    EXPECT_RGB(at(img, p.page_x(x), p.page_y(x < 5 ? 8 : 2)), 255, 255, 255, 0) << "background at x=" << x;
  }
  // The axes box is drawn on the layout's rectangle: dark at its left edge, white just inside.
  Rgb edge = at(img, p.plot.x, p.page_y(8));
  EXPECT_LT(edge.r, 160);
  EXPECT_RGB(at(img, p.plot.x + 3, p.page_y(7)), 255, 255, 255, 0);  // between ticks
  EXPECT_LT(at(img, p.plot.x + 3, p.page_y(8)).r, 160);              // on the tick at y = 8
  // At scale 2 the same data lands at twice the page coordinates.
  gs::render::Image big = render_image(f, 2.0);
  EXPECT_EQ(big.width, 800);
  EXPECT_EQ(big.height, 600);
  EXPECT_RGB(at(big, 2 * p.page_x(3.3), 2 * p.page_y(5)), 255, 0, 0, 0);
  EXPECT_RGB(at(big, 2 * p.page_x(3.3), 2 * p.page_y(7)), 255, 255, 255, 0);
}

TEST(Raster, ShadedSpanColoursItsXRangeOnly) {
  Figure f = fixed_box();
  f.panels[0].add_span(2, 4, "regather", {1, 0, 0, 0.5});
  f.panels[0].add_hline(9, "", {colors::green, 2, Dash::solid});
  const PanelLayout p = compute_layout(f).panels[0];
  gs::render::Image img = render_image(f, 1.0);
  const double y = p.page_y(6);
  EXPECT_RGB(at(img, p.page_x(3), y), 255, 128, 128, 2);
  EXPECT_RGB(at(img, p.page_x(2) + 2, y), 255, 128, 128, 2);
  EXPECT_RGB(at(img, p.page_x(4) - 2, y), 255, 128, 128, 2);
  EXPECT_RGB(at(img, p.page_x(2) - 2, y), 255, 255, 255, 0);
  EXPECT_RGB(at(img, p.page_x(4) + 2, y), 255, 255, 255, 0);
  EXPECT_RGB(at(img, p.page_x(1), y), 255, 255, 255, 0);
  EXPECT_RGB(at(img, p.page_x(7), y), 255, 255, 255, 0);
  // The span covers the full height of the box, and the reference line crosses it.
  EXPECT_RGB(at(img, p.page_x(3), p.page_y(0.2)), 255, 128, 128, 2);
  EXPECT_RGB(at(img, p.page_x(7), p.page_y(9)), 0, 153, 0, 1);
}

TEST(Raster, BandFillsBetweenLowerAndUpper) {
  Figure f = fixed_box();
  f.panels[0].add_band("mean ± sd", {0, 5, 10}, {2, 3, 2}, {4, 6, 4}, {0, 0, 1, 0.5});
  const PanelLayout p = compute_layout(f).panels[0];
  gs::render::Image img = render_image(f, 1.0);
  EXPECT_RGB(at(img, p.page_x(5), p.page_y(4.5)), 128, 128, 255, 2);
  EXPECT_RGB(at(img, p.page_x(1), p.page_y(3)), 128, 128, 255, 2);
  EXPECT_RGB(at(img, p.page_x(5), p.page_y(2.5)), 255, 255, 255, 0);  // below lower(5) = 3
  EXPECT_RGB(at(img, p.page_x(5), p.page_y(7)), 255, 255, 255, 0);    // above upper(5) = 6
}

TEST(Raster, MarkersOnALimitShowWholeOutsideOnesNot) {
  Figure f = fixed_box();
  f.panels[0].add_scatter("", {10, 10.3, 5}, {5, 2, 12}, colors::blue, Marker::square).size_pt = 8;
  const PanelLayout p = compute_layout(f).panels[0];
  gs::render::Image img = render_image(f, 1.0);
  EXPECT_RGB(at(img, p.page_x(10) - 2, p.page_y(5)), 0, 0, 255, 0);  // inside the box
  EXPECT_RGB(at(img, p.page_x(10) + 2, p.page_y(5)), 0, 0, 255, 0);  // beyond its right edge
  EXPECT_RGB(at(img, p.page_x(10) + 6, p.page_y(5)), 255, 255, 255, 0);
  // x = 10.3 and y = 12 are outside the limits: nothing drawn there.
  EXPECT_RGB(at(img, p.page_x(10.3), p.page_y(2)), 255, 255, 255, 0);
  EXPECT_RGB(at(img, p.page_x(5), p.page_y(10) - 3), 255, 255, 255, 0);
}

TEST(Raster, StackedPanelsShareTheXAxis) {
  Figure f;
  f.style.height_pt = 600;
  const char* names[] = {"X (m)", "Y (m)", "θ (degrees)"};
  for (int i = 0; i < 3; ++i) {
    Panel& p = f.add_panel();
    p.y.label = names[i];
    p.x.label = "Time (s)";
    p.legend = LegendPosition::none;
    p.y.min = 0;
    p.y.max = 6;
    p.add_line("COM", {0, 100 + 50.0 * i}, {1.0 + i, 1.0 + i}, {colors::red, 3, Dash::solid});
    p.add_line("Goal", {0, 20}, {3.0 + i, 3.0 + i}, {colors::blue, 3, Dash::solid});
  }
  f.panels[0].x.max = 255;
  Layout L = compute_layout(f);
  ASSERT_EQ(L.panels.size(), 3u);
  gs::render::Image img = render_image(f, 1.0);
  for (int i = 0; i < 3; ++i) {
    const PanelLayout& p = L.panels[i];
    EXPECT_EQ(p.x.lo, 0);
    EXPECT_EQ(p.x.hi, 255);
    EXPECT_EQ(p.plot.x, L.panels[0].plot.x);
    EXPECT_EQ(p.plot.w, L.panels[0].plot.w);
    EXPECT_EQ(p.x_tick_labels, i == 2);
    if (i > 0) {
      EXPECT_GT(p.plot.y, L.panels[i - 1].plot.y + L.panels[i - 1].plot.h);
    }
    EXPECT_RGB(at(img, p.page_x(50), p.page_y(1.0 + i)), 255, 0, 0, 0) << "panel " << i;
    EXPECT_RGB(at(img, p.page_x(10), p.page_y(3.0 + i)), 0, 0, 255, 0) << "panel " << i;
    EXPECT_RGB(at(img, p.page_x(30), p.page_y(3.0 + i)), 255, 255, 255, 0) << "panel " << i;
  }
}

TEST(Raster, UnicodeLabelsDrawGlyphs) {
  auto ink_in_label_strip = [](const std::string& label) {
    Figure f = fixed_box();
    f.panels[0].y.label = label;
    f.panels[0].add_line("", {0, 10}, {5, 5});
    const PanelLayout p = compute_layout(f).panels[0];
    gs::render::Image img = render_image(f, 2.0);
    int dark = 0;
    for (int y = static_cast<int>(2 * p.plot.y); y < static_cast<int>(2 * (p.plot.y + p.plot.h)); ++y)
      for (int x = 0; x < 2 * 22; ++x)
        if (img.row(y)[3 * x] < 128) ++dark;
    return dark;
  };
  EXPECT_EQ(ink_in_label_strip(" "), 0);  // same layout, no glyphs
  EXPECT_GT(ink_in_label_strip("θ"), 20);
  EXPECT_GT(ink_in_label_strip("°"), 5);
  EXPECT_GT(ink_in_label_strip("σ² (m²)"), 40);
}

// A figure with everything in it, for the output-format tests.
Figure full() {
  Figure f;
  f.title = "Door angle, C = {1/2, 5/8, 3/4, 1}·L";
  Panel& p = f.add_panel();
  p.x.label = "Time (s)";
  p.y.label = "θ (Degree) a < b & c";
  p.grid = true;
  std::vector<double> t, y1, y2, lo, hi;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(i * 0.1);
    y1.push_back(70 * (1 - std::exp(-i * 0.004)));
    y2.push_back(15 * std::sin(i * 0.02));
    lo.push_back(y1.back() - 5);
    hi.push_back(y1.back() + 5);
  }
  p.add_span(16.5, 27.6, "regather");
  p.add_band("mean ± sd", t, lo, hi, {0, 0.6, 0, 0.2});
  p.add_hline(30, "Goal");
  p.add_line("C = 5L/8", t, y1, {colors::green, 1.5, Dash::solid});
  p.add_line("C = L", t, y2, {colors::red, 1.0, Dash::dash_dot});
  p.add_scatter("samples", {5, 10, 15}, {10, 20, 30}, colors::blue, Marker::square);
  return f;
}

Figure fixed_box_with_line() {
  Figure f = fixed_box();
  f.panels[0].add_line("a", {0, 10}, {1, 9});
  return f;
}

TEST(Output, ByteIdenticalAcrossRenders) {
  Figure f = full();
  for (Format fmt : {Format::png, Format::svg, Format::pdf}) {
    std::string a = render_bytes(f, fmt);
    (void)render_bytes(fixed_box_with_line(), fmt);  // another document in between
    std::string b = render_bytes(f, fmt);
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "format " << static_cast<int>(fmt) << " differs between renders";
  }
}

TEST(Output, FormatsHaveTheirSignatures) {
  Figure f = full();
  std::string png = render_bytes(f, Format::png), svg = render_bytes(f, Format::svg),
              pdf = render_bytes(f, Format::pdf);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  // The pinned dates (cairo 1.16 writes them without the "D:" prefix; later versions add it).
  std::size_t created = pdf.find("/CreationDate ("), modified = pdf.find("/ModDate (");
  ASSERT_NE(created, std::string::npos);
  ASSERT_NE(modified, std::string::npos);
  EXPECT_NE(pdf.substr(created, 40).find("20000101000000Z)"), std::string::npos) << pdf.substr(created, 40);
  EXPECT_NE(pdf.substr(modified, 40).find("20000101000000Z)"), std::string::npos) << pdf.substr(modified, 40);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"560pt\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(Output, SvgCarriesTheLabelText) {
  std::string svg = render_bytes(full(), Format::svg);
  EXPECT_NE(svg.find(">Time (s)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">θ (Degree) a &lt; b &amp; c</text>"), std::string::npos);
  EXPECT_EQ(svg.find("a < b"), std::string::npos);  // never unescaped
  EXPECT_NE(svg.find(">C = 5L/8</text>"), std::string::npos);
  EXPECT_NE(svg.find(">regather</text>"), std::string::npos);
  EXPECT_NE(svg.find("<title>Door angle, C = {1/2, 5/8, 3/4, 1}·L</title>"), std::string::npos);
  // Each tick label is there once: 0, 5, ..., 30 on x.
  EXPECT_NE(svg.find(">25</text>"), std::string::npos);
  // The y label is rotated to read upwards.
  EXPECT_NE(svg.find("transform=\"rotate(-90.00"), std::string::npos);
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("gs_plot_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

using Save = TempDir;

TEST_F(Save, ByExtensionAndExplicitly) {
  Figure f = full();
  for (const char* name : {"fig.png", "fig.svg", "fig.pdf", "FIG.PDF"}) {
    save(f, path(name));
    EXPECT_EQ(read_file(path(name)), render_bytes(f, format_for_path(name))) << name;
  }
  save(f, path("plot.data"), Format::svg);
  EXPECT_EQ(read_file(path("plot.data")), read_file(path("fig.svg")));
  // Only the files asked for: no temporary files left behind.
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
    ++n;
  }
  EXPECT_EQ(n, 5);
}

TEST_F(Save, ErrorsLeaveNoFile) {
  Figure f = full();
  EXPECT_THROW(save(f, path("fig.jpg")), Error);
  EXPECT_THROW(save(f, path("fig")), Error);
  EXPECT_THROW(save(f, path("missing-dir/fig.png")), Error);
  f.panels[0].lines[0].y[7] = std::nan("");
  try {
    save(f, path("bad.png"));
    ADD_FAILURE() << "no error for NaN";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 'C = 5L/8': y[7] is NaN"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path("bad.png")));
  EXPECT_TRUE(std::filesystem::is_empty(dir_));
}

TEST(Errors, MalformedFiguresThrowNotCrash) {
  Figure f = fixed_box();
  f.panels[0].add_line("empty", {}, {});
  EXPECT_THROW(render_image(f), Error);
  EXPECT_THROW(render_bytes(f, Format::pdf), Error);

  f = fixed_box_with_line();
  f.panels[0].y.min = 5;
  f.panels[0].y.max = -5;
  EXPECT_THROW(render_image(f), Error);

  f = fixed_box_with_line();
  f.style.font_path = "/nonexistent/font.ttf";
  try {
    render_image(f);
    ADD_FAILURE() << "no error for a missing font";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load the font '/nonexistent/font.ttf'"), std::string::npos);
  }

  f = fixed_box_with_line();
  f.panels[0].lines[0].label = "中";
  try {
    render_image(f);
    ADD_FAILURE() << "no error for a glyph the font lacks";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("U+4E2D"), std::string::npos) << e.what();
  }

  f = fixed_box_with_line();
  EXPECT_THROW(render_image(f, 0.0), Error);
  EXPECT_THROW(render_image(f, -1.0), Error);
  f.style.height_pt = 10;
  EXPECT_THROW(render_image(f), Error);
}

}  // namespace
}  // namespace gs::plot
