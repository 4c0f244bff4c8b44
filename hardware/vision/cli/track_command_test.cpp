// SPDX-License-Identifier: MIT
// `globalswarm track` and `globalswarm camera-calibrate` as processes: the round trip run ->
// render (camera) -> track -> fit, every bad input of the source and the rig, and the
// calibration on rendered chessboards.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <thread>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/recording.h"
#include "hardware/cli/test_process.h"
#include "render/camera_model.h"
#include "render/image/image.h"

namespace gs::hardware {
namespace {

namespace fs = std::filesystem;

struct Proc : TestProcess {
  explicit Proc(std::vector<std::string> args) : TestProcess(GS_BINARY, std::move(args)) {}
};
struct Ffmpeg : TestProcess {
  explicit Ffmpeg(std::vector<std::string> args) : TestProcess("/usr/bin/ffmpeg", std::move(args)) {}
};

// The frame indices robots.csv holds, and its robot count.
std::set<long> frames_of(const std::string& robots_csv) {
  CsvReader csv(robots_csv);
  const int cf = csv.require("frame");
  std::set<long> out;
  while (csv.next()) out.insert(long(csv.integer(cf)));
  return out;
}

// A fresh folder of this process (ctest runs cases as processes, several at once, and other
// checkouts' suites may run beside), removed when the process ends.
std::string dir(const std::string& name) {
  static struct Removed {
    std::vector<fs::path> dirs;
    ~Removed() {
      std::error_code ec;
      for (const auto& d : dirs) fs::remove_all(d, ec);
    }
  } removed;
  const auto d = fs::path(::testing::TempDir()) / ("gs_track_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  removed.dirs.push_back(d);
  return d.string();
}

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// A [camera] rig.toml for a camera over the paper's table.
std::string camera_rig(const std::string& path, int w, int h, bool intrinsics = true, double camera_hz = 10) {
  render::OverheadCameraDef d;
  d.width_px = w;
  d.height_px = h;
  d.tilt_rad = 0.01;
  d.roll_rad = -0.015;
  d.fill = 0.9;
  d.dist = {-0.05, 0.01, 0, 0, 0};
  d.intrinsics = intrinsics;
  RecordingRig rig;
  rig.camera = render::overhead_camera(rig.rig, d);
  rig.camera_hz = camera_hz;
  write_recording_rig(path, rig);
  return path;
}

// The light log of a run: its trajectory's light_mask column, one row per change.
std::string light_log(const std::string& run, const std::string& path) {
  CsvReader csv(run + "/trajectory.csv");
  const int ct = csv.require("t_s"), cm = csv.require("light_mask");
  std::string out = "t_s,mask\n", last;
  while (csv.next()) {
    const std::string m(csv.cell(cm));
    if (m != last) out += std::string(csv.cell(ct)) + "," + m + "\n";
    last = m;
  }
  write_file_atomic(path, out);
  return path;
}

// A run of `scenario`, filmed at w x h and `fps` into d/foot (video v.mp4, rig.toml).
struct Filmed {
  std::string run, foot, video, rig;
};
Filmed film(const std::string& d, const std::vector<std::string>& run_args, int w, int h, double fps,
            const std::string& extra_render = "") {
  Filmed f{d + "/run", d + "/foot", d + "/foot/v.mp4", d + "/camera.toml"};
  std::vector<std::string> a = {"run"};
  a.insert(a.end(), run_args.begin(), run_args.end());
  a.insert(a.end(), {"--out", f.run, "--quiet"});
  Proc run(a);
  EXPECT_EQ(run.wait(60), 0) << run.output();
  camera_rig(f.rig, w, h, true, fps);
  std::vector<std::string> r = {"render", f.run,     "--camera-rig", f.rig,   "--out",
                                f.foot,   "--video", f.video,        "--fps", std::to_string(fps)};
  if (!extra_render.empty()) r.push_back(extra_render);
  Proc render(r);
  EXPECT_EQ(render.wait(300), 0) << render.output();
  return f;
}

TEST(TrackCommand, RoundTripRenderTrackFitRecoversTheSpeed) {
  // kilobot (24 robots, 1 cm/s) under a calibration program of the four compass lights, 5 s
  // each: filmed at 1280x720, 10 frames/s, tracked, fitted.
  const std::string d = dir("roundtrip");
  const Filmed f = film(d,
                        {"kilobot", "--set", "kilobot.program_masks=[1,4,16,64]", "--set", "kilobot.program_period_s=5",
                         "--set", "run.duration_s=40", "--set", "run.robots_every=6"},
                        1280, 720, 10);
  const std::string lights = light_log(f.run, d + "/lights.csv");
  Proc track({"track", f.video, "--rig", f.foot + "/rig.toml", "--out", d + "/rec", "--lights", lights});
  ASSERT_EQ(track.wait(300), 0) << track.output();
  EXPECT_TRUE(has(track.output(), "tracks: 24 started, 0 lost")) << track.output();
  EXPECT_TRUE(has(track.output(), "positions: corrected for parallax")) << track.output();
  EXPECT_TRUE(has(track.output(), "times from the stream's timestamps")) << track.output();
  const Recording rec = read_recording(d + "/rec");
  EXPECT_TRUE(rec.has_frame);
  EXPECT_TRUE(rec.rig.camera.present);
  EXPECT_EQ(rec.rig.camera.image_width_px, 1280);
  EXPECT_NEAR(rec.rig.camera_hz, 10, 1e-9);
  EXPECT_GE(rec.robots.size(), std::size_t(0.99 * 24 * 400));
  Proc fit({"fit", d + "/rec", "--out", d + "/cal.toml"});
  ASSERT_EQ(fit.wait(300), 0) << fit.output();
  const auto cal = toml::parse_file(d + "/cal.toml");
  const double speed = cal["robot"]["speed_mps"].value_or(0.0);
  std::printf("round trip: fitted speed %.6f m/s (truth 0.01), response time %.3f s (truth 0.5)\n", speed,
              cal["robot"]["response_time_s"].value_or(0.0));
  EXPECT_NEAR(speed, 0.01, 0.0005);  // within 5 %

  // Without the light log there is no lights.csv, and fit says it needs one.
  Proc bare({"track", f.video, "--rig", f.foot + "/rig.toml", "--out", d + "/bare", "--quiet"});
  ASSERT_EQ(bare.wait(300), 0) << bare.output();
  EXPECT_FALSE(fs::exists(d + "/bare/lights.csv"));
  EXPECT_TRUE(has(read_file(d + "/bare/track_summary.txt"), "no lights.csv, which fit needs"));
  Proc fit2({"fit", d + "/bare", "--out", d + "/cal2.toml"});
  EXPECT_EQ(fit2.wait(60), 2) << fit2.output();
  EXPECT_TRUE(has(fit2.output(), "missing lights.csv")) << fit2.output();
}

// A small filmed run for the bad-input cases: 6 robots, 2 s at 640x360, 10 frames/s, as frames.
struct Small {
  std::string d, run, rig, frames;
};
const Small& small() {
  static Small s = [] {
    Small x;
    x.d = dir("small");
    x.run = x.d + "/run";
    Proc run({"run", "kilobot", "--set", "robots.count=6", "--set", "run.duration_s=2", "--out", x.run, "--quiet"});
    EXPECT_EQ(run.wait(60), 0) << run.output();
    x.rig = camera_rig(x.d + "/camera.toml", 640, 360);
    x.frames = x.d + "/frames";
    Proc r({"render", x.run, "--camera-rig", x.rig, "--out", x.frames, "--fps", "10", "--quiet"});
    EXPECT_EQ(r.wait(120), 0) << r.output();
    Proc v({"render", x.run, "--camera-rig", x.rig, "--out", x.d + "/foot", "--video", x.d + "/v.mp4", "--fps", "10",
            "--quiet"});
    EXPECT_EQ(v.wait(120), 0) << v.output();
    return x;
  }();
  return s;
}

// --preview DIR: every N-th tracked frame, with a green ring around each detection, its id and
// the table's outline drawn on it, for a person to check; the recording is the same.
TEST(TrackCommand, PreviewDrawsTheDetectionsOnEveryNthFrame) {
  const Small& s = small();
  const std::string d = dir("preview");
  Proc t({"track", s.frames + "/frame_%06d.png", "--rig", s.rig, "--out", d + "/rec", "--preview", d + "/pv",
          "--preview-every", "5", "--quiet"});
  ASSERT_EQ(t.wait(60), 0) << t.output();
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(d + "/pv")) files.insert(e.path().filename().string());
  // 21 frames (0 .. 2 s at 10 frames/s): every 5th
  EXPECT_EQ(files, (std::set<std::string>{"preview_000000.png", "preview_000005.png", "preview_000010.png",
                                          "preview_000015.png", "preview_000020.png"}));
  EXPECT_EQ(frames_of(d + "/rec/robots.csv").size(), 21u);
  const render::Image pv = render::read_png(d + "/pv/preview_000005.png");
  const render::Image raw = render::read_png(s.frames + "/frame_000005.png");
  ASSERT_EQ(pv.width, raw.width);
  ASSERT_EQ(pv.height, raw.height);
  // The rings: pixels that became pure green. 6 robots of about 5 px radius make over 150.
  long green = 0;
  for (int y = 0; y < pv.height; ++y)
    for (int x = 0; x < pv.width; ++x) {
      const auto* p = pv.row(y) + pv.channels * x;
      const auto* r = raw.row(y) + raw.channels * x;
      if (p[1] > 200 && p[0] < 80 && p[2] < 80 && !(r[1] > 200 && r[0] < 80 && r[2] < 80)) ++green;
    }
  EXPECT_GE(green, 100) << "no detection drawn";
}

TEST(TrackBadInput, MissingOrCorruptVideo) {
  const Small& s = small();
  const std::string d = dir("corrupt");
  Proc missing({"track", d + "/nope.mp4", "--rig", s.rig, "--out", d + "/rec"});
  EXPECT_EQ(missing.wait(30), 2);
  EXPECT_TRUE(has(missing.output(), d + "/nope.mp4: no such file")) << missing.output();
  std::mt19937 rng(5);
  std::string junk(200000, '\0');
  for (auto& c : junk) c = char(rng());
  write_file_atomic(d + "/junk.mp4", junk);
  Proc corrupt({"track", d + "/junk.mp4", "--rig", s.rig, "--out", d + "/rec"});
  EXPECT_EQ(corrupt.wait(30), 2);
  EXPECT_TRUE(has(corrupt.output(), d + "/junk.mp4: ")) << corrupt.output();
  EXPECT_TRUE(has(corrupt.output(), "corrupt")) << corrupt.output();
  EXPECT_FALSE(fs::exists(d + "/rec"));
}

TEST(TrackBadInput, ZeroRobotsVisible) {
  const Small& s = small();
  const std::string d = dir("empty");
  Ffmpeg ff({"-loglevel", "error", "-f", "lavfi", "-i", "color=c=0xd8d8d4:s=640x360:r=10:d=2", "-c:v", "libx264",
             "-pix_fmt", "yuv420p", d + "/empty.mp4"});
  ASSERT_EQ(ff.wait(60), 0) << ff.output();
  Proc t({"track", d + "/empty.mp4", "--rig", s.rig, "--out", d + "/rec"});
  EXPECT_EQ(t.wait(60), 2);
  EXPECT_TRUE(has(t.output(), "no robot found in 20 frames")) << t.output();
  EXPECT_FALSE(fs::exists(d + "/rec/robots.csv"));
}

TEST(TrackBadInput, AFrameSizeThatChanges) {
  const Small& s = small();
  const std::string d = dir("resize");
  fs::copy(s.frames, d + "/frames");
  // Frame 12 of 20 at half the size: the corners no longer mean anything.
  Ffmpeg ff(
      {"-loglevel", "error", "-y", "-i", d + "/frames/frame_000012.png", "-vf", "scale=320:180", d + "/small.png"});
  ASSERT_EQ(ff.wait(30), 0) << ff.output();
  fs::rename(d + "/small.png", d + "/frames/frame_000012.png");
  Proc t({"track", d + "/frames/frame_%06d.png", "--rig", s.rig, "--out", d + "/rec"});
  EXPECT_EQ(t.wait(60), 2);
  EXPECT_TRUE(has(t.output(), "frame 12 is 320x180, the first was 640x360")) << t.output();
  // Every complete frame before it is kept.
  const auto frames = frames_of(d + "/rec/robots.csv");
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(*frames.begin(), 0);
  EXPECT_EQ(*frames.rbegin(), 11);
  EXPECT_EQ(frames.size(), 12u);
}

TEST(TrackBadInput, ATruncatedFileKeepsItsCompleteFramesAndSaysWhereItStopped) {
  const Small& s = small();
  const std::string d = dir("truncated");
  const std::string video = read_file(s.d + "/v.mp4");  // faststart: the index is at the front
  write_file_atomic(d + "/cut.mp4", video.substr(0, video.size() * 6 / 10));
  Proc t({"track", d + "/cut.mp4", "--rig", s.rig, "--out", d + "/rec"});
  EXPECT_EQ(t.wait(60), 3) << t.output();
  EXPECT_TRUE(has(t.output(), "of the 21 it announces (truncated or corrupt)")) << t.output();
  const auto frames = frames_of(d + "/rec/robots.csv");
  EXPECT_GE(frames.size(), 5u);
  EXPECT_LT(frames.size(), 21u);
  EXPECT_TRUE(has(read_file(d + "/rec/track_summary.txt"), "stopped: the file ends at frame"));
}

int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

// True once something listens on 127.0.0.1:port (read from /proc/net/tcp, so that the check
// takes no connection from a server that accepts only one); false after timeout_s.
bool listening(int port, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char want[32];
  std::snprintf(want, sizeof want, "0100007F:%04X", port);
  do {
    std::ifstream f("/proc/net/tcp");
    for (std::string l; std::getline(f, l);) {
      std::istringstream in(l);
      std::string sl, local, remote, state;
      in >> sl >> local >> remote >> state;
      if (local == want && state == "0A") return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (std::chrono::steady_clock::now() < until);
  return false;
}

// The frames ffmpeg has sent so far, from its -progress lines (frame=N).
long sent_frames(const std::string& out) {
  const auto p = out.rfind("frame=");
  return p == std::string::npos ? 0 : std::atol(out.c_str() + p + 6);
}

TEST(TrackBadInput, AStreamThatStopsMidRun) {
  // ffmpeg serves the video as MPEG-TS over TCP in real time and is killed once it has sent 8
  // of its 21 frames: the camera vanished. The recording keeps the frames that came and says
  // where the stream stopped. (Waits are on events, not on time: the machine may be loaded.)
  const Small& s = small();
  const std::string d = dir("stream");
  const int port = free_port();
  const std::string url = "tcp://127.0.0.1:" + std::to_string(port);
  Ffmpeg server({"-loglevel", "error", "-progress", "pipe:1", "-stats_period", "0.1", "-re", "-i", s.d + "/v.mp4", "-c",
                 "copy", "-f", "mpegts", url + "?listen=1"});
  ASSERT_TRUE(listening(port, 60)) << server.output();
  Proc t({"track", url, "--rig", s.rig, "--out", d + "/rec"});
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (int lines = 1; sent_frames(server.output()) < 8 && std::chrono::steady_clock::now() < until; ++lines)
    server.wait_lines(lines, 0.1);
  ASSERT_GE(sent_frames(server.output()), 8) << server.output();
  server.signal(SIGKILL);
  server.wait(10);
  const int code = t.wait(60);
  EXPECT_TRUE(code == 0 || code == 3) << t.output();
  EXPECT_TRUE(has(t.output(), "stopped: the stream ")) << t.output();
  EXPECT_TRUE(has(t.output(), " frames (last at t = ")) << t.output();
  const auto frames = frames_of(d + "/rec/robots.csv");
  EXPECT_GE(frames.size(), 3u);
  EXPECT_LT(frames.size(), 21u);
}

TEST(TrackBadInput, TheRigDoesNotFitTheVideo) {
  const Small& s = small();
  const std::string d = dir("rig");
  // A rig.toml for 1280x720 on a 640x360 video.
  camera_rig(d + "/hd.toml", 1280, 720);
  Proc size({"track", s.d + "/v.mp4", "--rig", d + "/hd.toml", "--out", d + "/rec"});
  EXPECT_EQ(size.wait(30), 2);
  EXPECT_TRUE(has(size.output(), "the video is 640x360, but " + d + "/hd.toml says camera.image_size_px = [1280, 720]"))
      << size.output();
  write_file_atomic(d + "/nocam.toml", "table_width_m = 1.5\n");
  Proc nocam({"track", s.d + "/v.mp4", "--rig", d + "/nocam.toml", "--out", d + "/rec"});
  EXPECT_EQ(nocam.wait(30), 2);
  EXPECT_TRUE(has(nocam.output(), d + "/nocam.toml: no [camera] table")) << nocam.output();
  write_file_atomic(d + "/bad.toml", "[camera]\ntable_corners_px = [[0, 0], [10, 10], [10, 0], [0, 10]]\n");
  Proc bad({"track", s.d + "/v.mp4", "--rig", d + "/bad.toml", "--out", d + "/rec"});
  EXPECT_EQ(bad.wait(30), 2);
  EXPECT_TRUE(has(bad.output(), "bad.toml:2: field 'camera.table_corners_px'")) << bad.output();
  EXPECT_FALSE(fs::exists(d + "/rec"));
}

// A 9x6 chessboard (10 x 7 squares of 25 mm, a white margin) seen by `c`'s camera.
render::Image chessboard(const CameraRig& c, double sq) {
  const double w = 12 * sq, h = 9 * sq;  // one square of margin each side
  const render::CameraModel m(c, w, h);
  render::Image img;
  img.width = c.image_width_px;
  img.height = c.image_height_px;
  img.pixels.assign(std::size_t(img.width) * img.height * 3, 60);  // a grey room behind the board
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      double acc = 0;
      int n = 0;
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          render::TablePoint p;
          if (!m.table_point(x + (i - 1) / 3.0, y + (j - 1) / 3.0, 0, p)) continue;
          ++n;
          if (p.x_m < 0 || p.y_m < 0 || p.x_m > w || p.y_m > h) {
            acc += 60;
            continue;
          }
          const int cx = int(std::floor(p.x_m / sq)) - 1, cy = int(std::floor(p.y_m / sq)) - 1;
          const bool black = cx >= 0 && cy >= 0 && cx < 10 && cy < 7 && (cx + cy) % 2 == 0;
          acc += black ? 25 : 235;
        }
      const auto v = std::uint8_t(std::lround(n ? acc / n : 60));
      auto* px = img.row(y) + 3 * x;
      px[0] = px[1] = px[2] = v;
    }
  return img;
}

TEST(CameraCalibrate, RecoversTheIntrinsicsOfRenderedChessboards) {
  const std::string d = dir("calib");
  const double sq = 0.025;
  RigDef board;
  board.table_width_m = 12 * sq;
  board.table_height_m = 9 * sq;
  CameraRig truth;
  int k = 0;
  for (double tilt : {-0.25, 0.0, 0.25})
    for (double roll : {-0.4, 0.1, 0.6}) {
      render::OverheadCameraDef def;
      def.width_px = 1280;
      def.height_px = 720;
      def.height_m = 0.6;
      def.fill = 0.45;
      def.tilt_rad = tilt;
      def.roll_rad = roll;
      def.dist = {-0.12, 0.05, 0.0, 0.0, 0.0};
      // A tilted camera looks past the board: move it so that the board stays in view.
      bool placed = false;
      for (double shift : {0.0, 1.0, -1.0}) {
        def.offset_y_m = shift * def.height_m * std::tan(tilt);
        try {
          truth = render::overhead_camera(board, def);
          placed = true;
          break;
        } catch (const Error&) {
        }
      }
      ASSERT_TRUE(placed) << "tilt " << tilt << " roll " << roll;
      render::write_png(d + "/view_" + std::to_string(k++) + ".png", chessboard(truth, sq));
    }
  Proc cal({"camera-calibrate", "--images", d + "/view_*.png", "--board", "9x6", "--square-m", "0.025", "--out",
            d + "/camera.toml"});
  ASSERT_EQ(cal.wait(120), 0) << cal.output();
  EXPECT_TRUE(has(cal.output(), "reprojection error: ")) << cal.output();
  const auto t = toml::parse_file(d + "/camera.toml");
  const auto cam = t["camera"];
  std::printf("calibration: fx %.2f (truth %.2f), cx %.2f (%.2f), cy %.2f (%.2f), k1 %.4f (%.4f)\n",
              cam["fx"].value_or(0.0), truth.fx_px, cam["cx"].value_or(0.0), truth.cx_px, cam["cy"].value_or(0.0),
              truth.cy_px, cam["dist"][0].value_or(0.0), truth.dist[0]);
  EXPECT_NEAR(cam["fx"].value_or(0.0), truth.fx_px, 0.01 * truth.fx_px);
  EXPECT_NEAR(cam["fy"].value_or(0.0), truth.fy_px, 0.01 * truth.fy_px);
  EXPECT_NEAR(cam["cx"].value_or(0.0), truth.cx_px, 5);
  EXPECT_NEAR(cam["cy"].value_or(0.0), truth.cy_px, 5);
  EXPECT_NEAR(cam["dist"][0].value_or(0.0), truth.dist[0], 0.02);
  EXPECT_EQ(cam["image_size_px"][0].value_or(0), 1280);
  // The wrong board size is found in none of them.
  Proc wrong({"camera-calibrate", "--images", d + "/view_*.png", "--board", "7x5", "--out", d + "/x.toml"});
  EXPECT_EQ(wrong.wait(120), 2);
  EXPECT_TRUE(has(wrong.output(), "the 7x5 board was found in 0 of 9 images; at least 5 are needed")) << wrong.output();
  Proc none({"camera-calibrate", "--images", d + "/nothing_*.png", "--out", d + "/x.toml"});
  EXPECT_EQ(none.wait(30), 2);
  EXPECT_TRUE(has(none.output(), "no image matches")) << none.output();
  EXPECT_FALSE(fs::exists(d + "/x.toml"));
}

}  // namespace
}  // namespace gs::hardware
