// SPDX-License-Identifier: MIT
// The recording format: round trip, every malformed-input message, and `run --record`'s observer.
#include "core/recording.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/calibration.h"
#include "core/error.h"

namespace gs {
namespace {

std::string tmp_dir(const std::string& name) {
  auto d = std::filesystem::path(testing::TempDir()) / ("gs_rec_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

std::string error_of(const std::string& dir) {
  try {
    read_recording(dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string make(const std::string& name, const std::string& robots, const std::string& lights,
                 const std::string& object = "") {
  std::string d = tmp_dir(name);
  if (!robots.empty()) write_file_atomic(d + "/robots.csv", robots);
  if (!lights.empty()) write_file_atomic(d + "/lights.csv", lights);
  if (!object.empty()) write_file_atomic(d + "/object.csv", object);
  return d;
}

const char* kRobots = "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6,0.5\n0.1,0,0.5,0.51\n";
const char* kLights = "t_s,mask\n0,1\n5,16\n";

TEST(Recording, RoundTripsBitForBit) {
  Recording r;
  r.has_theta = true;
  r.robots = {{0.0, 3, 0.1, 0.2, 0.3}, {0.0, 7, 1.0 / 3, 0.25, -1.0}, {0.1, 3, 0.1000001, 0.2, 0.3}};
  r.lights = {{0.0, 1}, {2.5, 255}, {7.0, 0}};
  r.object = {{0.0, 0.7, 0.6, 0.1}, {0.1, 0.71, 0.6, 0.11}};
  r.rig.camera_hz = 12.5;
  const std::string d = tmp_dir("roundtrip");
  write_recording(d, r);
  Recording b = read_recording(d);
  ASSERT_EQ(b.robots.size(), 3u);
  EXPECT_EQ(b.robots[1].x_m, 1.0 / 3);
  EXPECT_EQ(b.robots[1].id, 7);
  EXPECT_EQ(b.robots[2].theta_rad, 0.3);
  ASSERT_EQ(b.lights.size(), 3u);
  EXPECT_EQ(b.lights[1].mask, 255u);
  ASSERT_EQ(b.object.size(), 2u);
  EXPECT_EQ(b.object[1].theta_rad, 0.11);
  EXPECT_EQ(b.rig.camera_hz, 12.5);
  EXPECT_EQ(b.rig.rig.light_x_m.size(), 8u);
  EXPECT_EQ(b.rig.rig.light_x_m[1], 0.75 + 3);  // NE
}

TEST(Recording, MalformedInputsNameFileLineAndColumn) {
  EXPECT_NE(error_of("/no/such/recording").find("not a recording folder"), std::string::npos);
  EXPECT_NE(error_of(make("nolights", kRobots, "")).find("missing lights.csv"), std::string::npos);
  EXPECT_NE(error_of(make("norobots", "", kLights)).find("missing robots.csv"), std::string::npos);
  std::string e = error_of(make("nocol", "t_s,id,x_m\n0,0,1\n", kLights));
  EXPECT_NE(e.find("robots.csv:1"), std::string::npos) << e;
  EXPECT_NE(e.find("y_m"), std::string::npos) << e;
  e = error_of(make("nan", "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0.1,0,nan,0.5\n", kLights));
  EXPECT_NE(e.find("robots.csv:3: field 'x_m'"), std::string::npos) << e;
  e = error_of(make("back", "t_s,id,x_m,y_m\n0.2,0,0.5,0.5\n0.1,0,0.5,0.5\n", kLights));
  EXPECT_NE(e.find("robots.csv:3: field 't_s': time goes backwards"), std::string::npos) << e;
  e = error_of(make("lback", kRobots, "t_s,mask\n1,1\n0.5,2\n"));
  EXPECT_NE(e.find("lights.csv:3: field 't_s': time goes backwards"), std::string::npos) << e;
  e = error_of(make("bits", kRobots, "t_s,mask\n0,1\n1,256\n"));
  EXPECT_NE(e.find("lights.csv:3: field 'mask': 256 has unknown light bits"), std::string::npos) << e;
  e = error_of(make("negbits", kRobots, "t_s,mask\n0,-1\n"));
  EXPECT_NE(e.find("unknown light bits"), std::string::npos) << e;
  e = error_of(make("dup", "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6,0.5\n0,0,0.7,0.5\n", kLights));
  EXPECT_NE(e.find("robots.csv:4: field 'id': duplicate id 0"), std::string::npos) << e;
  e = error_of(make("id", "t_s,id,x_m,y_m\n0,1.5,0.5,0.5\n", kLights));
  EXPECT_NE(e.find("field 'id': expected an integer"), std::string::npos) << e;
  e = error_of(make("objcol", kRobots, kLights, "t_s,x_m,y_m\n0,1,1\n"));
  EXPECT_NE(e.find("object.csv:1"), std::string::npos) << e;
  EXPECT_NE(e.find("theta_rad"), std::string::npos) << e;
  e = error_of(make("nolightrows", kRobots, "t_s,mask\n"));
  EXPECT_NE(e.find("no light changes"), std::string::npos) << e;
  std::string d = make("rig", kRobots, kLights);
  write_file_atomic(d + "/rig.toml", "table_width_m = 1.5\ncamera_fps = 10\n");
  e = error_of(d);
  EXPECT_NE(e.find("rig.toml:2: field 'camera_fps': unknown key"), std::string::npos) << e;
  write_file_atomic(d + "/rig.toml", "light_x_m = [1, 2, 3]\n");
  e = error_of(d);
  EXPECT_NE(e.find("expected 8 values"), std::string::npos) << e;
  // A missing robot in a frame and an absent rig.toml are fine: defaults are the paper's rig.
  Recording ok = read_recording(make("ok", kRobots, kLights));
  EXPECT_EQ(ok.robots.size(), 3u);
  EXPECT_EQ(ok.rig.rig.table_width_m, 1.5);
}

TEST(Recording, RunRecorderSamplesTheCameraWithKnownImperfections) {
  Scenario s = load_scenario("kilobot");
  s.run.duration_s = 10;
  s.robots.count = 20;
  s.kilobot.program_masks = {1, 4};
  s.kilobot.program_period_s = 2.5;
  RecordOptions ro;
  ro.dir = tmp_dir("observer");
  ro.noise_m = 0.002;
  ro.dropout = 0.1;
  ro.outliers = 0.02;
  auto rec = make_recorder(s, ro);
  RunOptions o;
  o.quiet = true;
  o.observers.push_back(rec.get());
  o.keep_rows = true;
  run_scenario(s, o);
  Recording r = read_recording(ro.dir);
  EXPECT_EQ(r.rig.camera_hz, 10.0);
  std::map<double, int> frames;
  for (const auto& d : r.robots) frames[d.t_s]++;
  EXPECT_EQ(frames.size(), 101u);  // 0, 0.1, ..., 10 s
  const double per_frame = double(r.robots.size()) / double(frames.size());
  EXPECT_NEAR(per_frame, 18.0, 1.0);  // 10 % dropout of 20
  ASSERT_EQ(r.lights.size(), 5u);     // N, E, N, E, N at 0, 2.5, 5, 7.5, 10 s
  EXPECT_EQ(r.lights[0].mask, 1u);
  EXPECT_EQ(r.lights[1].mask, 4u);
  EXPECT_NEAR(r.lights[1].t_s, 2.5, 1e-9);
  EXPECT_TRUE(r.object.empty());
  // Force-mode scenarios cannot be recorded.
  EXPECT_THROW(make_recorder(load_scenario("door"), ro), Error);
  ro.dropout = 1.0;
  EXPECT_THROW(make_recorder(s, ro), Error);
}

TEST(Calibration, WritesReadsAndAppliesOnlyIdentifiedValues) {
  Calibration c;
  c.speed_mps = {0.0101, 0.0001, "fitted"};
  c.response_time_s = {std::nullopt, std::nullopt, "not identifiable: no light changes"};
  c.has_object = true;
  c.ground_friction = {0.31, 0.01, "fitted"};
  c.samples = 1000;
  const std::string d = tmp_dir("calib");
  write_file_atomic(d + "/c.toml", to_toml(c));
  Calibration b = read_calibration(d + "/c.toml");
  EXPECT_EQ(*b.speed_mps.value, 0.0101);
  EXPECT_EQ(*b.speed_mps.sd, 0.0001);
  EXPECT_FALSE(b.response_time_s.value);
  EXPECT_EQ(b.response_time_s.status, "not identifiable: no light changes");
  EXPECT_EQ(b.samples, 1000);
  Scenario s = load_scenario("kilobot");
  apply_calibration(b, d + "/c.toml", s);
  EXPECT_EQ(s.kilobot.speed_mps, 0.0101);
  EXPECT_EQ(s.kilobot.response_time_s, 0.5);  // unchanged: not identified
  EXPECT_EQ(s.physics.object_ground_friction, 0.31);
  write_file_atomic(d + "/bad.toml", "[robot]\nspeed = 1\n");
  try {
    read_calibration(d + "/bad.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:2: field 'robot.speed': unknown key"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gs
