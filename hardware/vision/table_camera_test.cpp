// SPDX-License-Identifier: MIT
// TableCamera (OpenCV) against render's CameraModel (its own maths): the two must agree, so that
// synthetic footage means what the tracker reads from it.
#include "hardware/vision/table_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "render/camera_model.h"

namespace gs::hardware::vision {
namespace {

CameraRig camera(bool intrinsics, double tilt = 0.012, double roll = 0.02) {
  render::OverheadCameraDef d;
  d.width_px = 1920;
  d.height_px = 1080;
  d.tilt_rad = tilt;
  d.roll_rad = roll;
  d.offset_x_m = 0.03;
  d.dist = {-0.08, 0.02, 0.0005, -0.0003, 0.0};
  d.intrinsics = intrinsics;
  d.fill = 0.9;
  return render::overhead_camera(RigDef{}, d);
}

TEST(TableCamera, AgreesWithTheRenderersCameraWithParallax) {
  const CameraRig c = camera(true);
  const TableCamera tc(c, 1.5, 1.2);
  const render::CameraModel m(c, 1.5, 1.2);
  ASSERT_TRUE(tc.corrects_parallax());
  double worst = 0;
  for (double x : {0.0, 0.2, 0.75, 1.3, 1.5})
    for (double y : {0.0, 0.3, 0.6, 1.1, 1.2})
      for (double z : {0.0, 0.03}) {
        const auto a = tc.to_image({{x, y}}, z)[0];
        const auto b = m.project(x, y, z);
        worst = std::max(worst, std::hypot(a.x - b.u_px, a.y - b.v_px));
        // And back: the pixel, at the same height, is the same table point.
        const auto back = tc.to_table({a}, z)[0];
        EXPECT_NEAR(back.x, x, 1e-7);
        EXPECT_NEAR(back.y, y, 1e-7);
      }
  EXPECT_LT(worst, 0.01) << "px";
  EXPECT_NEAR(tc.centre_m().z, 2.0, 1e-6);
}

TEST(TableCamera, ParallaxMovesARobotsTopOutwardFromTheNadir) {
  // A kilobot's top (3 cm) near a table corner, taken in the plane, is off its foot by about
  // 3 cm x (its distance from the nadir) / (camera height): ~1.4 cm at the corner for 2 m.
  const CameraRig c = camera(true, 0, 0);
  const TableCamera tc(c, 1.5, 1.2);
  const auto px = tc.to_image({{0.05, 0.05}}, 0.03)[0];
  const auto in_plane = tc.to_table({px}, 0.0)[0];
  const auto corrected = tc.to_table({px}, 0.03)[0];
  EXPECT_NEAR(corrected.x, 0.05, 1e-9);
  EXPECT_NEAR(corrected.y, 0.05, 1e-9);
  const double off = std::hypot(in_plane.x - 0.05, in_plane.y - 0.05);
  const double nadir = std::hypot(0.05 - tc.centre_m().x, 0.05 - tc.centre_m().y);
  EXPECT_NEAR(off, 0.03 * nadir / (2.0 - 0.03), 2e-4);
  EXPECT_GT(off, 0.012);
}

TEST(TableCamera, CornersOnlyIsTheHomography) {
  const CameraRig c = camera(false);
  const TableCamera tc(c, 1.5, 1.2);
  const render::CameraModel m(c, 1.5, 1.2);
  EXPECT_FALSE(tc.corrects_parallax());
  const auto corners = tc.to_table(
      {{c.table_corners_px[0][0], c.table_corners_px[0][1]}, {c.table_corners_px[2][0], c.table_corners_px[2][1]}},
      0.03);
  // (OpenCV's homography is solved in single precision: 0.1 um here.)
  EXPECT_NEAR(corners[0].x, 0, 1e-6);
  EXPECT_NEAR(corners[0].y, 0, 1e-6);
  EXPECT_NEAR(corners[1].x, 1.5, 1e-6);
  EXPECT_NEAR(corners[1].y, 1.2, 1e-6);
  for (double x : {0.1, 0.7, 1.4}) {
    const auto a = tc.to_image({{x, 0.5}}, 0)[0];
    const auto b = m.project(x, 0.5, 0);
    EXPECT_NEAR(a.x, b.u_px, 1e-4);
    EXPECT_NEAR(a.y, b.v_px, 1e-4);
  }
}

TEST(TableCamera, RefusesACameraUnderTheTable) {
  CameraRig c = camera(true);
  // Mirror the corners (SW <-> SE, NE <-> NW): only a camera below the table sees that.
  std::swap(c.table_corners_px[0], c.table_corners_px[1]);
  std::swap(c.table_corners_px[2], c.table_corners_px[3]);
  try {
    TableCamera tc(c, 1.5, 1.2);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("below the table"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs::hardware::vision
