// SPDX-License-Identifier: MIT
// gs::render::ViewSettings and the world-to-pixel fit.
//
// Why it exists: the same scene is drawn at several sizes (frames, contact-sheet tiles, tests).
// The world rectangle [0, W] x [0, H] is fitted into the image below a text band, with margins,
// aspect preserved and centred. Pixel coordinates are x right, y DOWN, origin at the top-left
// corner of the top-left pixel (pixel (i, j) covers [i, i+1) x [j, j+1)).
#pragma once

#include <cstdint>
#include <string>

#include "render/scene.h"

namespace gs::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

/// The colours of the original simulations (robots blue, object pink, walls brown, mean and
/// ellipse red, goal cyan, centre of mass orange, target green), plus the contact colour.
struct Palette {
  Rgb background{208, 208, 208};   ///< outside the walls
  Rgb floor{255, 255, 255};        ///< free region inside the walls
  Rgb wall{139, 90, 43};           ///< brown
  Rgb robot{30, 80, 220};          ///< blue
  Rgb robot_contact{255, 120, 0};  ///< orange: robots with rho_i = 1
  Rgb object{255, 105, 180};       ///< pink
  Rgb pivot{90, 90, 90};           ///< door hinge pivot
  Rgb mean{220, 20, 20};           ///< red: swarm mean and covariance ellipse
  Rgb goal{0, 190, 220};           ///< cyan
  Rgb com{255, 165, 0};            ///< orange: object centre of mass (with a dark ring)
  Rgb target{0, 160, 60};          ///< green: target pose / line
  Rgb input_arrow{20, 20, 20};     ///< global input u
  Rgb text{20, 20, 20};
  Rgb text_band{240, 240, 240};
};

struct ViewSettings {
  int width_px = 1280;
  int height_px = 720;
  int margin_px = 12;
  /// Height of the text band at the top; -1 = automatic (two lines of text), 0 = no band (the
  /// overlay is then not drawn).
  int text_band_px = -1;
  /// Arrow length for the input: |u| * arrow_m_per_N, capped at arrow_max_m (world metres).
  double arrow_m_per_N = 0.05;
  double arrow_max_m = 6.0;
  double ellipse_sigma = 1.5;  ///< ellipse half-axes = ellipse_sigma * sqrt(lambda) (original: 1.5)
  bool draw_trails = true;
  bool draw_text = true;
  Palette palette;
};

/// The affine world->pixel map of a view: px = offset_x + scale * x, py = offset_y - scale * y.
struct ViewTransform {
  double scale_px_per_m = 1.0;
  double offset_x_px = 0.0;
  double offset_y_px = 0.0;
  int text_band_px = 0;
  double font_px = 12.0;

  double px(double x_m) const { return offset_x_px + scale_px_per_m * x_m; }
  double py(double y_m) const { return offset_y_px - scale_px_per_m * y_m; }
};

/// Fits the scene's workspace into the view. Throws gs::Error for a non-positive image size or
/// workspace.
ViewTransform fit_view(const Scene& scene, const ViewSettings& view);

/// Parses "WxH" (e.g. "1280x720") into width and height; throws gs::Error for anything else or
/// for sizes outside 16..16384.
void parse_image_size(const std::string& text, int& width_px, int& height_px);

}  // namespace gs::render
