// SPDX-License-Identifier: MIT
// rig.toml's [camera] table: round trip through a recording, and every refusal naming file,
// line and key.
#include "core/camera_rig.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/recording.h"

namespace gs {
namespace {

std::string tmp_file(const std::string& name, const std::string& text) {
  const auto d = std::filesystem::path(testing::TempDir()) / "gs_camera_rig";
  std::filesystem::create_directories(d);
  const std::string p = (d / name).string();
  write_file_atomic(p, text);
  return p;
}

std::string error_of(const std::string& text) {
  const std::string p = tmp_file("rig.toml", text);
  try {
    read_recording_rig(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

const char* kCorners = "table_corners_px = [[300, 900], [1600, 880], [1580, 120], [320, 140]]\n";

TEST(CameraRig, AbsentTableMeansNoCamera) {
  const auto r = read_recording_rig(tmp_file("plain.toml", "table_width_m = 1.5\n"));
  EXPECT_FALSE(r.camera.present);
}

TEST(CameraRig, ReadsEveryKeyAndRoundTripsThroughARecording) {
  const std::string text = std::string("camera_hz = 30\n[camera]\n") + kCorners +
                           "image_size_px = [1920, 1080]\nfx = 1650.5\nfy = 1649\ncx = 961.25\ncy = 540.5\n"
                           "dist = [-0.12, 0.03, 0.001, -0.0005, 0.002]\nrobot_height_m = 0.034\n"
                           "object_height_m = 0.02\nobject_rgb = [250, 100, 170]\nrobot_polarity = \"light\"\n";
  const auto r = read_recording_rig(tmp_file("full.toml", text));
  ASSERT_TRUE(r.camera.present);
  EXPECT_DOUBLE_EQ(r.camera_hz, 30);
  EXPECT_EQ(r.camera.table_corners_px[2][0], 1580);
  EXPECT_EQ(r.camera.table_corners_px[3][1], 140);
  EXPECT_EQ(r.camera.image_width_px, 1920);
  EXPECT_EQ(r.camera.image_height_px, 1080);
  EXPECT_TRUE(r.camera.has_intrinsics);
  EXPECT_EQ(r.camera.fx_px, 1650.5);
  EXPECT_EQ(r.camera.cy_px, 540.5);
  EXPECT_EQ(r.camera.dist[0], -0.12);
  EXPECT_EQ(r.camera.dist[4], 0.002);
  EXPECT_EQ(r.camera.robot_height_m, 0.034);
  EXPECT_EQ(r.camera.object_height_m, 0.02);
  EXPECT_EQ(r.camera.object_rgb[1], 100);
  EXPECT_EQ(r.camera.robot_polarity, RobotPolarity::light);

  // Through write_recording and back: the same numbers.
  Recording rec;
  rec.robots = {{0.0, 0, 0.5, 0.5}};
  rec.lights = {{0.0, 1}};
  rec.rig = r;
  const auto dir = (std::filesystem::path(testing::TempDir()) / "gs_camera_rig_rec").string();
  write_recording(dir, rec);
  const auto back = read_recording(dir).rig.camera;
  EXPECT_TRUE(back.present);
  EXPECT_EQ(back.table_corners_px, r.camera.table_corners_px);
  EXPECT_EQ(back.fx_px, r.camera.fx_px);
  EXPECT_EQ(back.dist, r.camera.dist);
  EXPECT_EQ(back.object_rgb, r.camera.object_rgb);
  EXPECT_EQ(back.robot_polarity, r.camera.robot_polarity);
  EXPECT_EQ(back.image_width_px, 1920);
}

TEST(CameraRig, DefaultsWithCornersOnly) {
  const auto r = read_recording_rig(tmp_file("corners.toml", std::string("[camera]\n") + kCorners));
  EXPECT_TRUE(r.camera.present);
  EXPECT_FALSE(r.camera.has_intrinsics);
  EXPECT_EQ(r.camera.robot_height_m, 0.03);
  EXPECT_EQ(r.camera.object_rgb, (std::array<int, 3>{255, 105, 180}));
  EXPECT_EQ(r.camera.robot_polarity, RobotPolarity::automatic);
}

TEST(CameraRig, RefusesBadTables) {
  const std::string h = "[camera]\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {h, ":1: field 'camera.table_corners_px': missing"},
      {h + "table_corners_px = [[0, 0], [100, 0], [100, 100]]\n", "field 'camera.table_corners_px': expected 4"},
      {h + "table_corners_px = [[0, 0], [100, 0], [100, 100], [0]]\n", "expected a corner [u, v]"},
      // SW, NE, SE, NW: the edges cross.
      {h + "table_corners_px = [[300, 900], [1580, 120], [1600, 880], [320, 140]]\n",
       ":2: field 'camera.table_corners_px': the corners (SW, SE, NE, NW) do not form a convex quadrilateral"},
      // Three corners on a line.
      {h + "table_corners_px = [[0, 0], [50, 0], [100, 0], [0, 100]]\n", "convex quadrilateral"},
      {h + "table_corners_px = [[0, 0], [100, 0], [100, nan], [0, 100]]\n", "must be finite"},
      {h + kCorners + "fx = 1000\nfy = 1000\n", "field 'camera.fx': give all of fx, fy, cx, cy"},
      {h + kCorners + "dist = [0.1, 0, 0, 0, 0]\n", "field 'camera.dist': distortion coefficients need the intrinsics"},
      {h + kCorners + "fx = 1000\nfy = 1000\ncx = 960\ncy = 540\ndist = [0.1, 0]\n", "expected 4 or 5 distortion"},
      {h + kCorners + "image_size_px = [1280, 720]\nfx = 1000\nfy = 1000\ncx = 960\ncy = 740\n",
       ":3: field 'camera.image_size_px': the principal point (960, 740) lies outside the 1280x720 image"},
      {h + kCorners + "image_size_px = [8, 720]\n", "field 'camera.image_size_px': 8 is out of range"},
      {h + kCorners + "fx = -5\nfy = 1000\ncx = 960\ncy = 540\n", "field 'camera.fx': -5 is out of range"},
      {h + kCorners + "object_rgb = [255, 300, 0]\n", "field 'camera.object_rgb': 300 is out of range"},
      {h + kCorners + "robot_polarity = \"blue\"\n", "field 'camera.robot_polarity': expected \"auto\""},
      {h + kCorners + "lens = 3\n", ":3: field 'camera.lens': unknown key"},
      {"camera = 3\n", "field 'camera': expected a [camera] table"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.text << "\n-> " << e;
    EXPECT_NE(e.find("rig.toml"), std::string::npos) << e;
  }
}

TEST(CameraRig, ConvexQuad) {
  EXPECT_TRUE(is_convex_quad({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, 0.5));
  EXPECT_TRUE(is_convex_quad({{{0, 1}, {1, 1}, {1, 0}, {0, 0}}}, 0.5));        // the other orientation
  EXPECT_FALSE(is_convex_quad({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, 2.0));       // too small
  EXPECT_FALSE(is_convex_quad({{{0, 0}, {1, 0}, {0.2, 0.2}, {0, 1}}}, 0.01));  // a dent
}

}  // namespace
}  // namespace gs
