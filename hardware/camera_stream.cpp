// SPDX-License-Identifier: MIT
#include "hardware/camera_stream.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/csv.h"
#include "core/error.h"
#include "core/recording.h"
#include "render/camera_model.h"
#include "render/camera_view.h"
#include "render/video_pipe.h"

namespace gs::hardware {
namespace {

// "tcp://127.0.0.1:PORT" (or localhost) -> PORT; 0 picks a free one.
int parse_port(const std::string& url) {
  const std::string head = "tcp://";
  if (url.rfind(head, 0) != 0) throw Error("--camera-url '" + url + "': expected tcp://127.0.0.1:PORT");
  const std::string rest = url.substr(head.size());
  const auto colon = rest.rfind(':');
  const std::string host = colon == std::string::npos ? "" : rest.substr(0, colon);
  std::int64_t port = -1;
  if (colon == std::string::npos || !parse_int(rest.substr(colon + 1), port) || port < 0 || port > 65535)
    throw Error("--camera-url '" + url + "': expected tcp://127.0.0.1:PORT, PORT 0..65535");
  if (host != "127.0.0.1" && host != "localhost")
    throw Error("--camera-url '" + url + "': only 127.0.0.1 (localhost) is allowed");
  if (port > 0) return int(port);
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

}  // namespace

struct CameraStream::Frame {
  render::CameraScene scene;
};

CameraStream::CameraStream(const Scenario& sc, const CameraStreamOptions& o) {
  if (!(o.camera_hz > 0 && o.camera_hz <= 240)) throw Error("--camera-hz must be in (0, 240] for the camera");
  url_ = "tcp://127.0.0.1:" + std::to_string(parse_port(o.url));
  rig_toml_ = o.rig_toml;
  if (rig_toml_.empty())
    rig_toml_ =
        (std::filesystem::temp_directory_path() / ("globalswarm-virtual-camera-" + std::to_string(getpid()) + ".toml"))
            .string();
  struct stat st {};
  if (!o.rig_toml.empty() && ::stat(o.rig_toml.c_str(), &st) == 0) {
    const RecordingRig rig = read_recording_rig(o.rig_toml);
    if (!rig.camera.present) throw Error(o.rig_toml + ": no [camera] table for the virtual camera");
    camera_ = rig.camera;
    if (camera_.image_width_px <= 0) {
      camera_.image_width_px = o.width_px;
      camera_.image_height_px = o.height_px;
    }
  } else {
    render::OverheadCameraDef d;
    d.width_px = o.width_px;
    d.height_px = o.height_px;
    d.fill = 0.9;
    d.dist = {-0.03, 0.005, 0, 0, 0};
    camera_ = render::overhead_camera(sc.rig, d);
    RecordingRig rig;
    rig.rig = sc.rig;
    rig.robot_radius_m = sc.robots.radius_m;
    rig.camera_hz = o.camera_hz;
    rig.camera = camera_;
    write_recording_rig(rig_toml_, rig);
  }
  render::CameraGeometry g;
  g.rig = sc.rig;
  g.robot_radius_m = sc.robots.radius_m;
  if (sc.object.kind != ObjectKind::none) {
    g.object_length_m = sc.object.length_m;
    g.object_width_m = sc.object.width_m;
  }
  if (sc.object.kind == ObjectKind::door) {
    g.pivot_m = {sc.object.pivot_x_m, sc.object.pivot_y_m};
    g.pivot_radius_m = sc.object.pivot_radius_m;
  }
  render::CameraLook look;
  look.seed = sc.run.seed;
  view_ = std::make_unique<render::CameraView>(camera_, g, look);
  render::VideoPipeOptions vo;
  vo.fps = o.camera_hz;
  vo.low_latency = true;
  vo.crf = 20;
  vo.mjpeg = o.lockstep;
  pipe_ = std::make_unique<render::VideoPipe>(url_ + "?listen=1", view_->width(), view_->height(), vo);
  thread_ = std::thread([this] { run(); });
}

CameraStream::~CameraStream() {
  {
    std::lock_guard lk(mu_);
    closing_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  pipe_->abort();  // a write still waiting for a reader fails
  if (thread_.joinable()) thread_.join();
}

void CameraStream::submit(const VirtualTable& table) {
  auto f = std::make_unique<Frame>();
  const TrackerFrame tf = table.frame();
  for (const auto& r : tf.robots) f->scene.robots_m.push_back({r.x_m, r.y_m});
  f->scene.object_kind = table.scenario().object.kind;
  f->scene.has_object = table.has_object();
  if (f->scene.has_object) {
    const Pose p = table.object_pose();
    f->scene.object_m = {p.x_m, p.y_m};
    f->scene.object_theta_rad = p.theta_rad;
  }
  f->scene.light_mask = table.light_mask() > 0 ? unsigned(table.light_mask()) : 0u;
  std::unique_lock lk(mu_);
  f->scene.frame_index = next_index_++;
  if (!connected_) {
    // No reader yet (ffmpeg holds the first frame until one connects): keep only the newest.
    queue_.clear();
  } else {
    cv_.wait(lk, [&] { return queue_.size() < 2 || closing_ || !error_.empty(); });
  }
  if (closing_ || !error_.empty()) return;
  queue_.push_back(std::move(f));
  cv_.notify_all();
}

void CameraStream::run() {
  for (;;) {
    std::unique_ptr<Frame> f;
    {
      std::unique_lock lk(mu_);
      cv_.wait(lk, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      f = std::move(queue_.front());
      queue_.pop_front();
      cv_.notify_all();
    }
    try {
      pipe_->write(view_->render(f->scene));
      std::lock_guard lk(mu_);
      ++sent_;
      connected_ = true;
    } catch (const Error& e) {
      std::lock_guard lk(mu_);
      error_ = e.what();
      cv_.notify_all();
      return;
    }
  }
}

void CameraStream::wait_listening(double timeout_s) {
  // /proc/net/tcp, not a connection: ffmpeg's listen=1 accepts one reader only.
  const std::string port = url_.substr(url_.rfind(':') + 1);
  char want[32];
  std::snprintf(want, sizeof want, "0100007F:%04X", std::stoi(port));
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    std::ifstream f("/proc/net/tcp");
    for (std::string l; std::getline(f, l);) {
      std::istringstream in(l);
      std::string sl, local, remote, state;
      in >> sl >> local >> remote >> state;
      if (local == want && state == "0A") return;
    }
    {
      std::lock_guard lk(mu_);
      if (!error_.empty()) throw Error("virtual-rig camera: " + error_);
    }
    if (std::chrono::steady_clock::now() > until)
      throw Error(fmt::format("virtual-rig camera: ffmpeg does not listen on {} after {} s", url_, timeout_s));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool CameraStream::connected() const {
  std::lock_guard lk(mu_);
  return connected_;
}

std::string CameraStream::error() const {
  std::lock_guard lk(mu_);
  return error_;
}

long CameraStream::finish() {
  {
    std::lock_guard lk(mu_);
    closing_ = true;  // the queued frames are still sent, if a reader ever came
    if (!connected_) queue_.clear();
  }
  cv_.notify_all();
  if (!connected()) pipe_->abort();
  if (thread_.joinable()) thread_.join();
  try {
    pipe_->finish();
  } catch (const Error&) {
    // The reader went away first: the stream is over either way.
  }
  std::lock_guard lk(mu_);
  return sent_;
}

}  // namespace gs::hardware
