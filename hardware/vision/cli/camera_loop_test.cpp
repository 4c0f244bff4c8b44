// SPDX-License-Identifier: MIT
// The whole loop with no hardware, as processes, in lock-step: `virtual-rig rig-door --lockstep
// --camera-url` films its simulated table and streams it (Motion JPEG, each frame decodable as it
// arrives); `validate --tracker camera:URL` decodes and tracks each frame and answers it with its
// light command before the rig simulates the next one. So the numbers are exact, whatever the
// machine's load: every frame of the duration is recorded (duration x camera_hz, plus the frame
// at t = 0) at its simulated time, nearly all 97 robots are tracked in each, every frame's light
// command is acknowledged, and two runs with one seed give the same recording byte for byte.
// A host that stops answering stops the rig with exit 3, naming the frame. Without --lockstep the
// stream is H.264 in real time, and only what holds at any speed is checked.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "core/csv.h"
#include "core/recording.h"
#include "hardware/cli/test_process.h"

namespace gs::hardware {
namespace {

namespace fs = std::filesystem;

struct Proc : TestProcess {
  explicit Proc(std::vector<std::string> args) : TestProcess(GS_BINARY, std::move(args)) {}
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TempDir {
  std::string path;
  TempDir() : path((fs::path(::testing::TempDir()) / ("gs_camera_loop_" + std::to_string(::getpid()))).string()) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    if (!::testing::Test::HasFailure()) fs::remove_all(path);
  }
};

// The virtual rig's three lines: the serial port, and the camera's URL and rig.toml.
struct RigLines {
  std::string serial, url, rig_toml;
};

bool rig_lines(Proc& rig, RigLines& out) {
  if (!rig.wait_lines(3, 60)) return false;
  out.serial = rig.line(0).rfind("serial ", 0) == 0 ? rig.line(0).substr(7) : "";
  std::smatch m;
  const std::string cam = rig.line(2);
  if (!std::regex_match(cam, m, std::regex("camera (tcp://127\\.0\\.0\\.1:[0-9]+) rig (.+)"))) return false;
  out.url = m[1];
  out.rig_toml = m[2];
  return !out.serial.empty();
}

// loop.csv's frame times, masks, modes and robot counts, one line per frame (its other columns
// are host clock times).
std::string loop_decisions(const std::string& path) {
  CsvReader in(path);
  const int ct = in.require("frame_t_s"), cm = in.require("mask"), cmo = in.require("mode"),
            cn = in.require("n_robots");
  std::string out;
  while (in.next())
    out += std::string(in.cell(ct)) + "," + std::string(in.cell(cm)) + "," + std::string(in.cell(cmo)) + "," +
           std::string(in.cell(cn)) + "\n";
  return out;
}

constexpr double kDurationS = 6, kCameraHz = 10;
constexpr long kFrames = 61;  // duration x camera_hz, and the frame at t = 0

// One lock-step camera loop of rig-door, seed `seed`, recorded into `rec`.
void camera_lockstep_run(const std::string& dir, const std::string& rec, const std::string& seed) {
  Proc rig({"virtual-rig", "rig-door", "--lockstep", "--seed", seed, "--duration", "6", "--camera-url",
            "tcp://127.0.0.1:0", "--camera-rig", dir + "/camera.toml", "--wait", "60"});
  RigLines l;
  ASSERT_TRUE(rig_lines(rig, l)) << rig.output();
  EXPECT_EQ(l.rig_toml, dir + "/camera.toml");
  Proc v({"validate", "rig-door", "--port", l.serial, "--tracker", "camera:" + l.url, "--rig", l.rig_toml, "--out", rec,
          "--duration", "6", "--tracker-timeout", "20"});
  ASSERT_EQ(v.wait(180), 0) << v.output();
  ASSERT_EQ(rig.wait(60), 0) << rig.output();
  const std::string vout = v.output(), rout = rig.output();
  std::printf("camera lock-step loop: validate %.1f s, rig %.1f s of wall time for %g s\n", v.seconds(), rig.seconds(),
              kDurationS);
  // Every frame answered: the rig streamed 61 frames, and its firmware took 61 answers and the
  // final off (62 commands); validate tracked 61 frames, none dropped, each acknowledged.
  EXPECT_NE(rout.find("camera_frames=61"), std::string::npos) << rout;
  EXPECT_NE(rout.find("commands=62 "), std::string::npos) << rout;
  EXPECT_NE(vout.find("stopped duration"), std::string::npos) << vout;
  EXPECT_NE(vout.find("frames=61 "), std::string::npos) << vout;
  EXPECT_NE(vout.find("commands=62"), std::string::npos) << vout;
  EXPECT_NE(vout.find("61 frames tracked (0 dropped while the loop was busy)"), std::string::npos) << vout;
  EXPECT_NE(vout.find("97 tracks started, 0 lost"), std::string::npos) << vout;
}

TEST(CameraLoop, LockstepRecordsEveryFrameAndTheSameSeedGivesTheSameRecording) {
  TempDir d;
  camera_lockstep_run(d.path, d.path + "/a", "1");
  if (HasFatalFailure()) return;
  camera_lockstep_run(d.path, d.path + "/b", "1");
  if (HasFatalFailure()) return;

  const Recording rec = read_recording(d.path + "/a");
  EXPECT_TRUE(rec.has_frame);
  EXPECT_TRUE(rec.rig.camera.present);
  EXPECT_DOUBLE_EQ(rec.rig.camera_hz, kCameraHz);
  // Each frame at its simulated time (frame / camera_hz), with nearly all 97 robots.
  std::map<long, long> per_frame;
  for (const auto& r : rec.robots) {
    ++per_frame[r.frame];
    EXPECT_NEAR(r.t_s, double(r.frame) / kCameraHz, 1e-9) << r.frame;
  }
  ASSERT_EQ(long(per_frame.size()), kFrames);
  EXPECT_EQ(per_frame.begin()->first, 0);
  EXPECT_EQ(per_frame.rbegin()->first, kFrames - 1);
  for (const auto& [frame, n] : per_frame) EXPECT_GE(n, 95) << "frame " << frame;  // of 97
  ASSERT_EQ(long(rec.object.size()), kFrames);
  EXPECT_LT(std::abs(rec.object.back().theta_rad), 0.01);  // the door at rest, within 0.6 degrees
  // The lights: the controller's push light from the first frame, off at the end.
  ASSERT_GE(rec.lights.size(), 2u);
  EXPECT_EQ(rec.lights.front().t_s, 0.0);
  EXPECT_NE(rec.lights.front().mask, 0u);
  EXPECT_EQ(rec.lights.back().mask, 0u);
  EXPECT_NEAR(rec.lights.back().t_s, kDurationS, 1e-9);
  // loop.csv: one row per frame, each with its mask, acknowledged after the frame was decoded.
  CsvReader loop(d.path + "/a/loop.csv");
  const int ca = loop.require("acked_s"), cr = loop.require("received_s"), cm = loop.require("mask"),
            cn = loop.require("n_robots");
  long rows = 0;
  while (loop.next()) {
    EXPECT_GE(loop.number(ca), loop.number(cr));
    EXPECT_NE(loop.number(cm), 0.0);
    EXPECT_GE(loop.number(cn), 95.0);
    ++rows;
  }
  EXPECT_EQ(rows, kFrames);

  // The same seed, the same recording; in loop.csv all but the host clock's columns.
  for (const char* f : {"robots.csv", "lights.csv", "object.csv", "rig.toml"})
    EXPECT_EQ(slurp(d.path + "/a/" + f), slurp(d.path + "/b/" + f)) << f;
  EXPECT_EQ(loop_decisions(d.path + "/a/loop.csv"), loop_decisions(d.path + "/b/loop.csv"));
}

// A host that answered the first frame and then nothing (`lights --set N` holds its light, and
// sends no keep-alive to a lock-step rig): the rig stops at the next frame with exit 3.
TEST(CameraLoop, LockstepAHostThatStopsAnsweringStopsTheRig) {
  TempDir d;
  Proc rig({"virtual-rig", "rig-door", "--lockstep", "--lockstep-timeout", "2", "--duration", "6", "--camera-url",
            "tcp://127.0.0.1:0", "--camera-rig", d.path + "/camera.toml", "--wait", "60"});
  RigLines l;
  ASSERT_TRUE(rig_lines(rig, l)) << rig.output();
  Proc lights({"lights", "--port", l.serial, "--set", "N"});
  ASSERT_TRUE(lights.wait_lines(1, 30)) << lights.output();  // "lights on: 0x01 N ...": acknowledged
  // The video's reader: the rig starts when it connects (frame 0 is all it will get).
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(std::uint16_t(std::stoi(l.url.substr(l.url.rfind(':') + 1))));
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  EXPECT_EQ(rig.wait(60), 3) << rig.output();
  ::close(fd);
  EXPECT_NE(rig.output().find("lock-step: the host did not answer the frame at t_s=0.100 within 2 s"),
            std::string::npos)
      << rig.output();
  lights.signal(SIGINT);
  EXPECT_EQ(lights.wait(30), 0) << lights.output();
}

// Without --lockstep the stream is H.264 (MPEG-TS, zerolatency) in real time, as a camera's
// would be: what holds at any speed is checked (the run stops at its duration with the lights
// off, every tracked frame is recorded with its video frame index, nearly all robots tracked,
// the latency measured).
TEST(CameraLoop, RealTimeH264StreamFilmedTrackedAndLit) {
  TempDir d;
  Proc rig({"virtual-rig", "rig-door", "--duration", "6", "--camera-url", "tcp://127.0.0.1:0", "--camera-rig",
            d.path + "/camera.toml", "--wait", "30"});
  RigLines l;
  ASSERT_TRUE(rig_lines(rig, l)) << rig.output();
  Proc v({"validate", "rig-door", "--port", l.serial, "--tracker", "camera:" + l.url, "--rig", l.rig_toml, "--out",
          d.path + "/rec", "--duration", "4", "--tracker-timeout", "10"});
  EXPECT_EQ(v.wait(180), 0) << v.output();
  EXPECT_NE(v.output().find("stopped duration"), std::string::npos) << v.output();
  std::smatch lat;
  const std::string vout = v.output();
  ASSERT_TRUE(std::regex_search(vout, lat, std::regex("latency frame->ack mean_ms=([0-9.]+) max_ms=([0-9.]+)")))
      << vout;
  std::printf(
      "camera loop in real time: latency from a decoded frame to its light acknowledged: mean %s ms, max %s ms\n",
      lat[1].str().c_str(), lat[2].str().c_str());
  EXPECT_GT(std::stod(lat[1]), 0.0);
  EXPECT_NE(vout.find("97 tracks started"), std::string::npos) << vout;
  EXPECT_EQ(rig.wait(120), 0) << rig.output();
  EXPECT_NE(rig.output().find("camera_frames="), std::string::npos) << rig.output();

  const Recording rec = read_recording(d.path + "/rec");
  EXPECT_TRUE(rec.has_frame);
  std::map<long, long> per_frame;
  for (const auto& r : rec.robots) ++per_frame[r.frame];
  ASSERT_GE(per_frame.size(), 10u);
  EXPECT_GE(double(rec.robots.size()) / double(per_frame.size()), 95.0);  // of 97
  EXPECT_GE(rec.lights.size(), 2u);                                       // a light on, and off at the end
  EXPECT_EQ(rec.lights.back().mask, 0u);
  EXPECT_FALSE(rec.object.empty());
}

}  // namespace
}  // namespace gs::hardware
