// SPDX-License-Identifier: MIT
// Text with cairo on the read-back image. Only the rows that receive text are converted to
// cairo's 32-bit layout and back, so the cost is a few hundred microseconds per frame.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "render/renderer.h"

namespace gs::render {
namespace {

/// A cairo RGB24 view of rows [y0, y1) of an RGB image; written back on commit().
class RowSurface {
 public:
  RowSurface(Image& img, int y0, int y1) : img_(img), y0_(std::max(0, y0)), y1_(std::min(img.height, y1)) {
    const int h = std::max(1, y1_ - y0_);
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width, h);
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) throw Error("render: cairo surface failed");
    cairo_surface_flush(surface_);
    unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    for (int y = y0_; y < y1_; ++y) {
      const std::uint8_t* src = img.row(y);
      auto* dst = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(y - y0_) * stride);
      for (int x = 0; x < img.width; ++x, src += img.channels) {
        dst[x] = (std::uint32_t{src[0]} << 16) | (std::uint32_t{src[1]} << 8) | src[2];
      }
    }
    cairo_surface_mark_dirty(surface_);
    cr_ = cairo_create(surface_);
    cairo_translate(cr_, 0.0, -y0_);
    cairo_font_options_t* fo = cairo_font_options_create();
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr_, fo);
    cairo_font_options_destroy(fo);
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
  ~RowSurface() {
    if (cr_ != nullptr) cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  cairo_t* cr() { return cr_; }
  void commit() {
    cairo_surface_flush(surface_);
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    for (int y = y0_; y < y1_; ++y) {
      std::uint8_t* dst = img_.row(y);
      const auto* src = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y - y0_) * stride);
      for (int x = 0; x < img_.width; ++x, dst += img_.channels) {
        dst[0] = static_cast<std::uint8_t>(src[x] >> 16);
        dst[1] = static_cast<std::uint8_t>(src[x] >> 8);
        dst[2] = static_cast<std::uint8_t>(src[x]);
      }
    }
  }

 private:
  Image& img_;
  int y0_, y1_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

void set_rgb(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

}  // namespace

void draw_overlay(Image& image, const Scene& scene, const ViewSettings& view, const ViewTransform& t) {
  if (!view.draw_text || t.text_band_px <= 0) return;
  RowSurface rs(image, 0, t.text_band_px);
  cairo_t* cr = rs.cr();
  set_rgb(cr, view.palette.text_band);
  cairo_rectangle(cr, 0, 0, image.width, t.text_band_px);
  cairo_fill(cr);
  set_rgb(cr, view.palette.text);
  cairo_set_font_size(cr, t.font_px);
  const double pad = 0.3 * t.font_px;
  for (std::size_t i = 0; i < scene.overlay_lines.size(); ++i) {
    const double baseline = pad + t.font_px * (1.0 + 1.35 * static_cast<double>(i));
    cairo_move_to(cr, view.margin_px, baseline);
    cairo_show_text(cr, scene.overlay_lines[i].c_str());
  }
  rs.commit();
}

void draw_label(Image& image, const std::string& text, double x_px, double y_px, double font_px) {
  const int y0 = static_cast<int>(std::floor(y_px));
  const int y1 = static_cast<int>(std::ceil(y_px + 1.6 * font_px)) + 1;
  RowSurface rs(image, y0, y1);
  cairo_t* cr = rs.cr();
  cairo_set_font_size(cr, font_px);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  const double pad = 0.3 * font_px;
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.85);
  cairo_rectangle(cr, x_px, y_px, ext.x_advance + 2 * pad, 1.5 * font_px);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.08, 0.08, 0.08);
  cairo_move_to(cr, x_px + pad, y_px + 1.15 * font_px);
  cairo_show_text(cr, text.c_str());
  rs.commit();
}

}  // namespace gs::render
