// SPDX-License-Identifier: MIT
#include "render/view.h"

#include <algorithm>
#include <cmath>

#include "core/csv.h"
#include "core/error.h"

namespace gs::render {

ViewTransform fit_view(const Scene& scene, const ViewSettings& view) {
  if (view.width_px <= 0 || view.height_px <= 0 || view.width_px > 16384 || view.height_px > 16384) {
    throw Error("render: image size must be between 1x1 and 16384x16384 pixels");
  }
  const double w = scene.workspace_width_m, h = scene.workspace_height_m;
  if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(w) || !std::isfinite(h)) {
    throw Error("render: workspace width and height must be positive and finite");
  }
  ViewTransform t;
  t.font_px = std::max(10.0, std::round(view.height_px / 48.0));
  if (view.text_band_px >= 0) {
    t.text_band_px = view.text_band_px;
  } else if (view.draw_text && !scene.overlay_lines.empty()) {
    const double lines = static_cast<double>(scene.overlay_lines.size());
    t.text_band_px = static_cast<int>(std::ceil(lines * 1.35 * t.font_px + 0.6 * t.font_px));
  }
  t.text_band_px = std::clamp(t.text_band_px, 0, view.height_px / 2);
  const double avail_w = view.width_px - 2.0 * view.margin_px;
  const double avail_h = view.height_px - t.text_band_px - 2.0 * view.margin_px;
  if (avail_w <= 1.0 || avail_h <= 1.0) throw Error("render: image too small for its margins");
  t.scale_px_per_m = std::min(avail_w / w, avail_h / h);
  t.offset_x_px = 0.5 * (view.width_px - t.scale_px_per_m * w);
  const double top = t.text_band_px + 0.5 * (view.height_px - t.text_band_px - t.scale_px_per_m * h);
  t.offset_y_px = top + t.scale_px_per_m * h;
  return t;
}

void parse_image_size(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  std::int64_t a = 0, b = 0;
  if (x == std::string::npos || !parse_int(text.substr(0, x), a) || !parse_int(text.substr(x + 1), b) || a < 16 ||
      b < 16 || a > 16384 || b > 16384) {
    throw Error("--size: '" + text + "' is not WIDTHxHEIGHT in pixels (16..16384), e.g. 1280x720");
  }
  w = static_cast<int>(a);
  h = static_cast<int>(b);
}

}  // namespace gs::render
