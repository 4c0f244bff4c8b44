// SPDX-License-Identifier: MIT
// The renderer's CPU parts, which need no OpenGL context: the world-to-pixel fit, the backend
// names and the covariance ellipse. The drawing itself is tested in renderer_gl_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "render/geometry.h"
#include "render/gl_context.h"
#include "render/view.h"

namespace gs::render {
namespace {

TEST(RendererTest, FitViewPreservesAspectAndCentres) {
  // A 20 x 10 m workspace at 400 x 220 px with 10 px margins and no text band: the world fits at
  // 19 px/m (height-limited: 200/10 < 380/20), 380 x 190 px, centred: x from 10, y from 15.
  Scene scene;
  scene.workspace_width_m = 20.0;
  scene.workspace_height_m = 10.0;
  ViewSettings view;
  view.width_px = 400;
  view.height_px = 220;
  view.margin_px = 10;
  view.text_band_px = 0;
  const ViewTransform t = fit_view(scene, view);
  EXPECT_DOUBLE_EQ(t.scale_px_per_m, 19.0);
  EXPECT_DOUBLE_EQ(t.px(0.0), 10.0);
  EXPECT_DOUBLE_EQ(t.px(20.0), 390.0);
  EXPECT_DOUBLE_EQ(t.py(10.0), 15.0);
  EXPECT_DOUBLE_EQ(t.py(0.0), 205.0);
}

TEST(RendererTest, BackendNames) {
  EXPECT_EQ(parse_gl_backend("egl"), GlBackend::egl);
  EXPECT_EQ(parse_gl_backend("osmesa"), GlBackend::osmesa);
  EXPECT_EQ(parse_gl_backend("auto"), GlBackend::automatic);
  EXPECT_THROW(parse_gl_backend("glx"), Error);
}

TEST(RendererTest, CovarianceEllipseAxes) {
  SwarmStats s;
  s.var_x_m2 = 4.0;
  s.var_y_m2 = 1.0;
  EllipseAxes e = covariance_ellipse(s, 1.5);
  EXPECT_DOUBLE_EQ(e.major_full_m, 6.0);  // 3 sqrt(4)
  EXPECT_DOUBLE_EQ(e.minor_full_m, 3.0);
  EXPECT_DOUBLE_EQ(e.angle_rad, 0.0);
  s.var_x_m2 = 2.0;
  s.var_y_m2 = 2.0;
  s.cov_xy_m2 = 1.0;  // eigenvalues 3 and 1, first axis at 45 degrees
  e = covariance_ellipse(s, 1.5);
  EXPECT_NEAR(e.major_full_m, 3.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(e.minor_full_m, 3.0, 1e-12);
  EXPECT_NEAR(e.angle_rad, 3.14159265358979323846 / 4.0, 1e-12);
}

}  // namespace
}  // namespace gs::render
