// SPDX-License-Identifier: MIT
// The whole loop with no hardware, as processes: `virtual-rig rig-door --camera-url` films its
// simulated table and streams it as H.264; `validate --tracker camera:URL` decodes and tracks it
// and lights the virtual table's lights over the pty. This runs in real time on a shared machine,
// so it checks what must hold at any speed: the run ends at its duration with the lights off,
// every tracked frame is recorded with its video frame index, nearly all 97 robots are tracked in
// each frame, lights were commanded and acknowledged, and the latency was measured.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <regex>
#include <set>

#include "core/csv.h"
#include "core/recording.h"
#include "hardware/cli/test_process.h"

namespace gs::hardware {
namespace {

namespace fs = std::filesystem;

struct Proc : TestProcess {
  explicit Proc(std::vector<std::string> args) : TestProcess(GS_BINARY, std::move(args)) {}
};

TEST(CameraLoop, VirtualRigFilmedTrackedAndLit) {
  const auto d = (fs::path(::testing::TempDir()) / ("gs_camera_loop_" + std::to_string(::getpid()))).string();
  fs::remove_all(d);
  fs::create_directories(d);
  Proc rig({"virtual-rig", "rig-door", "--duration", "12", "--camera-url", "tcp://127.0.0.1:0", "--camera-rig",
            d + "/camera.toml", "--wait", "30"});
  ASSERT_TRUE(rig.wait_lines(3, 30)) << rig.output();
  const std::string serial = rig.line(0).substr(7);
  std::smatch m;
  const std::string cam_line = rig.line(2);
  ASSERT_TRUE(std::regex_match(cam_line, m, std::regex("camera (tcp://127\\.0\\.0\\.1:[0-9]+) rig (.+)"))) << cam_line;
  const std::string url = m[1], rig_toml = m[2];
  EXPECT_EQ(rig_toml, d + "/camera.toml");
  Proc v({"validate", "rig-door", "--port", serial, "--tracker", "camera:" + url, "--rig", rig_toml, "--out",
          d + "/rec", "--duration", "6", "--tracker-timeout", "10"});
  EXPECT_EQ(v.wait(180), 0) << v.output();
  EXPECT_NE(v.output().find("stopped duration"), std::string::npos) << v.output();
  std::smatch lat;
  const std::string vout = v.output();
  ASSERT_TRUE(std::regex_search(vout, lat, std::regex("latency frame->ack mean_ms=([0-9.]+) max_ms=([0-9.]+)")))
      << vout;
  std::printf("camera loop: latency from a decoded frame to its light acknowledged: mean %s ms, max %s ms\n",
              lat[1].str().c_str(), lat[2].str().c_str());
  EXPECT_GT(std::stod(lat[1]), 0.0);
  EXPECT_NE(v.output().find("97 tracks started"), std::string::npos) << v.output();
  EXPECT_EQ(rig.wait(120), 0) << rig.output();
  EXPECT_NE(rig.output().find("camera_frames="), std::string::npos) << rig.output();

  const Recording rec = read_recording(d + "/rec");
  EXPECT_TRUE(rec.has_frame);
  EXPECT_TRUE(rec.rig.camera.present);
  std::set<long> frames;
  for (const auto& r : rec.robots) frames.insert(r.frame);
  ASSERT_GE(frames.size(), 10u);
  EXPECT_GE(double(rec.robots.size()) / double(frames.size()), 95.0);  // of 97
  EXPECT_GE(rec.lights.size(), 2u);                                    // a light on, and off at the end
  EXPECT_EQ(rec.lights.back().mask, 0u);
  EXPECT_FALSE(rec.object.empty());
  CsvReader loop(d + "/rec/loop.csv");
  const int ca = loop.require("acked_s"), cr = loop.require("received_s");
  long rows = 0;
  while (loop.next()) {
    EXPECT_GE(loop.number(ca), loop.number(cr));  // acknowledged after the frame left the decoder
    ++rows;
  }
  EXPECT_EQ(rows, long(frames.size()));
  if (!::testing::Test::HasFailure()) fs::remove_all(d);
}

}  // namespace
}  // namespace gs::hardware
