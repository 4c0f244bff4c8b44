// SPDX-License-Identifier: MIT
// GL tests of the renderer: colours at known places, determinism, OSMesa == EGL, anti-aliasing.
// Its main() is tests/gl_test_main.cpp: without an OpenGL context the binary is skipped (exit 77),
// or fails under GS_REQUIRE_ALL=1. The renderer's CPU parts are tested in renderer_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>

#include "render/geometry.h"
#include "render/renderer.h"
#include "tests/gl_test_main.h"

namespace gs::render {
namespace {

using tests::renderer_on;

Rgb pixel(const Image& img, int x, int y) {
  const std::uint8_t* p = img.row(y) + 3 * x;
  return {p[0], p[1], p[2]};
}

std::string str(Rgb c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

// A 20 x 10 m workspace drawn at 400 x 220 px with 10 px margins and no text: the world fits at
// 19 px/m (height-limited: 200/10 < 380/20), 380 x 190 px, centred: x from 10, y from 15.
Scene known_scene() {
  Scene s;
  s.workspace_width_m = 20.0;
  s.workspace_height_m = 10.0;
  s.wall_thickness_m = 0.5;
  s.object.kind = ObjectKind::rectangle;
  s.object.centre_m = {14.0, 5.0};
  s.object.length_m = 4.0;
  s.object.width_m = 1.0;
  s.object.theta_rad = 0.0;
  s.robots.push_back({5.0, 5.0, 0.5, false});
  s.robots.push_back({8.0, 5.0, 0.5, true});
  s.goal_m = Vec2{10.0, 2.0};
  return s;
}

ViewSettings known_view() {
  ViewSettings v;
  v.width_px = 400;
  v.height_px = 220;
  v.margin_px = 10;
  v.text_band_px = 0;
  return v;
}

TEST(RendererTest, KnownGeometryGivesExpectedColours) {
  auto r = renderer_on(GlBackend::automatic);
  const Scene s = known_scene();
  const ViewSettings v = known_view();
  const Image img = r->render(s, v);
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 220);
  ASSERT_EQ(img.channels, 3);
  const ViewTransform t = fit_view(s, v);
  auto at = [&](double x_m, double y_m) {
    return pixel(img, static_cast<int>(std::floor(t.px(x_m))), static_cast<int>(std::floor(t.py(y_m))));
  };
  const Palette& p = v.palette;
  EXPECT_EQ(at(5.0, 5.0), p.robot) << str(at(5.0, 5.0));
  EXPECT_EQ(at(8.0, 5.0), p.robot_contact) << str(at(8.0, 5.0));
  EXPECT_EQ(at(15.5, 5.0), p.object) << str(at(15.5, 5.0));  // on the object, clear of the COM marker
  EXPECT_EQ(at(14.0, 5.0), p.com) << str(at(14.0, 5.0));     // COM marker at the centre
  EXPECT_EQ(at(13.0, 5.8), p.floor) << str(at(13.0, 5.8));   // just above the 1 m wide object
  EXPECT_EQ(at(10.0, 2.0), p.goal) << str(at(10.0, 2.0));
  EXPECT_EQ(at(10.0, 8.0), p.floor) << str(at(10.0, 8.0));
  EXPECT_EQ(at(0.25, 5.0), p.wall) << str(at(0.25, 5.0));  // inside the 0.5 m wall band
  EXPECT_EQ(at(10.0, 9.75), p.wall) << str(at(10.0, 9.75));
  EXPECT_EQ(pixel(img, 3, 110), p.background) << str(pixel(img, 3, 110));  // left margin
  EXPECT_EQ(pixel(img, 200, 5), p.background) << str(pixel(img, 200, 5));  // top margin
  EXPECT_EQ(pixel(img, 200, 215), p.background);                           // bottom margin
}

TEST(RendererTest, RotatedObjectCoversItsMajorAxis) {
  auto r = renderer_on(GlBackend::automatic);
  Scene s = known_scene();
  s.object.theta_rad = 3.14159265358979323846 / 2.0;  // major axis vertical: 1 m wide, 4 m tall
  const ViewSettings v = known_view();
  const Image img = r->render(s, v);
  const ViewTransform t = fit_view(s, v);
  auto at = [&](double x_m, double y_m) {
    return pixel(img, static_cast<int>(std::floor(t.px(x_m))), static_cast<int>(std::floor(t.py(y_m))));
  };
  EXPECT_EQ(at(14.0, 6.5), v.palette.object) << str(at(14.0, 6.5));
  EXPECT_EQ(at(14.0, 3.5), v.palette.object) << str(at(14.0, 3.5));
  EXPECT_EQ(at(15.5, 5.0), v.palette.floor) << str(at(15.5, 5.0));
}

TEST(RendererTest, DoorPivotAndSwarmMarkers) {
  auto r = renderer_on(GlBackend::automatic);
  Scene s = known_scene();
  s.object.kind = ObjectKind::door;
  s.object.pivot_m = {14.0, 1.5};
  s.object.pivot_radius_m = 0.6;
  SwarmStats st;
  st.mean_m = {6.5, 7.0};
  st.var_x_m2 = 1.0;
  st.var_y_m2 = 1.0;
  s.swarm = st;
  const ViewSettings v = known_view();
  const Image img = r->render(s, v);
  const ViewTransform t = fit_view(s, v);
  auto at = [&](double x_m, double y_m) {
    return pixel(img, static_cast<int>(std::floor(t.px(x_m))), static_cast<int>(std::floor(t.py(y_m))));
  };
  EXPECT_EQ(at(14.0, 1.3), v.palette.pivot) << str(at(14.0, 1.3));
  EXPECT_EQ(at(6.5, 7.0), v.palette.mean) << str(at(6.5, 7.0));
  // The ellipse at 1.5 sigma of unit variance is a circle of radius 1.5 m around the mean.
  // The line is 1.5 px wide, so its pixels blend red into the floor: look for a reddish pixel.
  bool reddish = false;
  for (int dx = -1; dx <= 1; ++dx) {
    const Rgb c = pixel(img, static_cast<int>(std::floor(t.px(8.0))) + dx, static_cast<int>(std::floor(t.py(7.0))));
    reddish = reddish || (c.r > 200 && c.g < 130 && c.b < 130);
  }
  EXPECT_TRUE(reddish) << str(at(8.0, 7.0));
  EXPECT_EQ(at(6.5, 7.0 + 1.5 + 0.3), v.palette.floor);
  EXPECT_EQ(at(6.5 + 0.8, 7.0), v.palette.floor) << str(at(7.3, 7.0));
}

TEST(RendererTest, SameInputGivesIdenticalPixels) {
  auto r = renderer_on(GlBackend::automatic);
  Scene s = known_scene();
  s.overlay_lines = {"t = 1.000 s  mode: push", "theta = 12.5 deg"};
  ViewSettings v = known_view();
  v.text_band_px = -1;
  const Image a = r->render(s, v);
  ViewSettings other = v;
  other.width_px = 320;  // a frame of another size in between must not leave anything behind
  (void)r->render(s, other);
  const Image b = r->render(s, v);
  EXPECT_EQ(pixel_sha256(a), pixel_sha256(b));
  auto r2 = renderer_on(GlBackend::automatic);
  EXPECT_EQ(pixel_sha256(a), pixel_sha256(r2->render(s, v)));
}

TEST(RendererTest, DiscEdgesAreAntialiased) {
  auto r = renderer_on(GlBackend::automatic);
  const Scene s = known_scene();
  const ViewSettings v = known_view();
  const Image img = r->render(s, v);
  const ViewTransform t = fit_view(s, v);
  // Along the row through the blue robot, the rim pixels blend blue into the white floor.
  const int y = static_cast<int>(std::floor(t.py(5.0)));
  std::set<int> blues;
  for (int x = static_cast<int>(t.px(4.0)); x <= static_cast<int>(t.px(6.0)); ++x) blues.insert(pixel(img, x, y).r);
  int intermediate = 0;
  for (int red : blues) intermediate += (red > v.palette.robot.r && red < 255) ? 1 : 0;
  EXPECT_GE(intermediate, 1) << "no blended rim pixel: edges are not anti-aliased";
}

TEST(RendererTest, OverlayTextIsDrawnInTheBand) {
  auto r = renderer_on(GlBackend::automatic);
  Scene s = known_scene();
  s.overlay_lines = {"t = 12.350 s   step 741   mode: push"};
  ViewSettings v = known_view();
  v.text_band_px = -1;
  const Image img = r->render(s, v);
  const ViewTransform t = fit_view(s, v);
  ASSERT_GT(t.text_band_px, 0);
  int dark = 0;
  for (int y = 0; y < t.text_band_px; ++y)
    for (int x = 0; x < img.width; ++x) dark += pixel(img, x, y).r < 100 ? 1 : 0;
  EXPECT_GT(dark, 50) << "no text pixels in the band";
  EXPECT_EQ(pixel(img, img.width - 2, 1), v.palette.text_band);
}

TEST(RendererTest, OsMesaAndEglGiveIdenticalPixels) {
  auto a = renderer_on(GlBackend::osmesa);
  auto b = renderer_on(GlBackend::egl);
  Scene s = known_scene();
  SwarmStats st;
  st.mean_m = {6.5, 5.0};
  st.var_x_m2 = 2.0;
  st.var_y_m2 = 0.5;
  st.cov_xy_m2 = 0.3;
  s.swarm = st;
  s.input_N = Vec2{30.0, 10.0};
  s.target_line = TargetLine{0.5, 0.8660254037844386, -8.0};
  s.target_pose = TargetPose{{16.0, 7.0}, 1.0, 4.2, 1.05};
  for (int i = 0; i < 100; ++i) s.robots.push_back({2.0 + 0.37 * (i % 10), 1.0 + 0.41 * (i / 10), 0.2, i % 3 == 0});
  s.overlay_lines = {"t = 3.000 s   mode: push", "n_contact = 33"};
  ViewSettings v;  // 1280 x 720, text band
  const Image ia = a->render(s, v);
  const Image ib = b->render(s, v);
  EXPECT_EQ(a->backend(), GlBackend::osmesa);
  EXPECT_EQ(b->backend(), GlBackend::egl);
  EXPECT_EQ(pixel_sha256(ia), pixel_sha256(ib));
}

}  // namespace
}  // namespace gs::render
