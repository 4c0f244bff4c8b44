// SPDX-License-Identifier: MIT
// `globalswarm track SOURCE --rig rig.toml --out RECORDING [--scenario NAME] [--lights lights.csv]
//  [--start S] [--duration S] [--preview DIR]`: a video of the rig -> a recording (fit/README's
// format) of the kilobots and the object, in table coordinates.
//
// SOURCE is whatever hardware/vision/video_source.h reads (a video file, frames/%06d.png,
// /dev/video0, rtsp:// tcp:// http://). The camera is rig.toml's [camera] table; the object's size
// and, for a door, its pivot come from --scenario, rig.toml's object_length_m/object_width_m
// override them. The recording gets robots.csv and object.csv (with the video's frame index),
// rig.toml (with the camera, camera_hz = the video's rate), lights.csv only from --lights, and
// track_summary.txt (the summary printed at the end). Times are the video's (its timestamps, or
// frame / fps) plus --time-offset, which puts them on the light log's clock.
//
// Exit codes: 0; 2 for bad input (nothing written), a frame size that changed, or no robot
// found; 3 when the source stopped early (the recording holds every complete frame up to
// there and the summary says where it stopped); 128 + N on signal N (the recording written).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/cli/registry.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/recording.h"
#include "core/scenario.h"
#include "hardware/signal_guard.h"
#include "hardware/vision/camera_tracker.h"
#include "hardware/vision/capture/capture.h"
#include "hardware/vision/track_setup.h"
#include "hardware/vision/video_source.h"

namespace gs::hardware::vision {
namespace {

struct Args {
  std::string source, rig, out, scenario, lights, preview;
  double start_s = 0, duration_s = -1, time_offset_s = 0;
  long preview_every = 30;
  bool quiet = false;
};

void draw_preview(cv::Mat& img, const CameraFrame& f, const CameraTracker& tr) {
  const auto& cam = tr.camera();
  cv::polylines(img, cam.table_outline_px(), true, {255, 200, 0}, 1, cv::LINE_AA);
  std::vector<cv::Point2d> table;
  for (const auto& r : f.robots) table.push_back(r.p_m);
  const auto px = cam.to_image(table, cam.rig().robot_height_m);
  const double rad = tr.detector().radius_px();
  for (std::size_t i = 0; i < px.size(); ++i) {
    cv::circle(img, px[i], int(std::lround(rad)), {0, 255, 0}, 1, cv::LINE_AA);
    cv::putText(img, std::to_string(f.robots[i].id), px[i] + cv::Point2d(-rad * 0.6, rad * 0.35),
                cv::FONT_HERSHEY_PLAIN, std::max(0.6, rad / 16), {0, 255, 255}, 1, cv::LINE_AA);
  }
  if (f.has_object && tr.object_locator())
    cv::polylines(img, tr.object_locator()->outline_px(f.object), true, {255, 0, 255}, 2, cv::LINE_AA);
  cv::putText(img, fmt::format("frame {}  t = {:.3f} s  robots {}", f.index, f.t_s, f.robots.size()), {10, 24},
              cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 0, 255}, 2, cv::LINE_AA);
}

void run(const Args& a) {
  if (!(a.start_s >= 0)) throw Error("track: --start must be >= 0 s");
  if (a.preview_every < 1) throw Error("track: --preview-every must be at least 1");
  TrackSetup setup = make_track_setup(a.rig, a.scenario);
  SignalGuard guard;
  VideoSourceOptions vo;
  vo.fps_fallback = setup.rig.camera_hz;
  VideoSource src(a.source, vo);
  fit_image_size(setup.rig, src.width(), src.height(), a.rig, a.source);
  if (src.kind() != "images") setup.rig.camera_hz = src.fps();
  Recording rec;
  rec.has_frame = true;
  if (!a.lights.empty()) rec.lights = read_light_log(a.lights);
  CameraTracker tracker(setup.rig, setup.options);
  if (!a.preview.empty()) make_dirs(a.preview);

  const long expected =
      src.kind() == "file" && src.fps() > 0 ? long(std::ceil((a.duration_s >= 0 ? a.duration_s : 1e9) * src.fps())) : 0;
  Progress progress("track", expected > 0 && expected < 1e8 ? expected : 0, a.quiet);
  VideoFrame vf;
  double t_first = 0;
  bool have_first = false;
  long frames = 0, min_det = -1, max_det = 0;
  std::string stop;
  int exit_code = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  for (;;) {
    if (guard.stop_requested()) {
      stop = fmt::format("stopped by signal {}", guard.signal_number());
      exit_code = 128 + guard.signal_number();
      break;
    }
    bool got = false;
    try {
      got = src.next(vf);
    } catch (const Error& e) {
      stop = e.what();
      exit_code = 2;
      break;
    }
    if (!got) {
      stop = src.end_reason();
      if (src.ended_early()) exit_code = 3;
      break;
    }
    if (!have_first) {
      t_first = vf.t_s;
      have_first = true;
    }
    if (vf.t_s < t_first + a.start_s - 1e-9) continue;
    if (a.duration_s >= 0 && vf.t_s >= t_first + a.start_s + a.duration_s - 1e-9) {
      stop = fmt::format("end of --duration {} s", a.duration_s);
      break;
    }
    const CameraFrame f = tracker.process(vf.bgr, vf.t_s + a.time_offset_s, vf.index);
    for (const auto& r : f.robots) {
      Detection d;
      d.t_s = f.t_s;
      d.id = r.id;
      d.x_m = r.p_m.x;
      d.y_m = r.p_m.y;
      d.frame = f.index;
      rec.robots.push_back(d);
    }
    if (f.has_object) {
      ObjectSample o{f.t_s, f.object.x_m, f.object.y_m, f.object.theta_rad};
      o.frame = f.index;
      rec.object.push_back(o);
    }
    const long n = long(f.robots.size());
    min_det = min_det < 0 ? n : std::min(min_det, n);
    max_det = std::max(max_det, n);
    if (!a.preview.empty() && frames % a.preview_every == 0) {
      cv::Mat img = vf.bgr.clone();
      draw_preview(img, f, tracker);
      const std::string path = fmt::format("{}/preview_{:06d}.png", a.preview, f.index);
      if (!Capture::write_image(path, img)) throw Error("track: cannot write the preview " + path);
    }
    ++frames;
    progress.update(frames);
  }
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (frames == 0) throw Error(fmt::format("track: {}: no frame to track ({})", a.source, stop));
  if (rec.robots.empty())
    throw Error(
        fmt::format("track: {}: no robot found in {} frames: check the camera's table_corners_px, "
                    "robot_polarity and robot_radius_m in {} (nothing written)",
                    a.source, frames, a.rig));

  rec.rig = setup.rig;
  make_dirs(a.out);
  for (const char* stale : {"lights.csv", "object.csv"}) {  // from an earlier recording in this folder
    const bool writes = std::string(stale) == "lights.csv" ? !rec.lights.empty() : !rec.object.empty();
    std::error_code ec;
    if (!writes) std::filesystem::remove(a.out + "/" + stale, ec);
  }
  write_recording(a.out, rec);

  const auto& cs = tracker.summary();
  const auto& ts = tracker.tracks();
  std::string s;
  s += fmt::format("source: {} ({}, {}x{}, {:.4g} frames/s, times from {})\n", a.source, src.kind(), src.width(),
                   src.height(), src.fps(), src.stream_timestamps() ? "the stream's timestamps" : "frame / fps");
  s += fmt::format("stopped: {}\n", stop);
  s += fmt::format("frames: {} in {:.1f} s ({:.1f} frames/s)\n", frames, wall, double(frames) / std::max(wall, 1e-9));
  s += fmt::format("robots per frame: mean {:.2f}, min {}, max {} (second look near tracks: {} detections)\n",
                   double(rec.robots.size()) / double(frames), min_det, max_det, cs.second_chance);
  s += fmt::format("tracks: {} started, {} lost, {} gaps bridged, {} tentative dropped\n", ts.tracks_started,
                   ts.tracks_lost, ts.gaps_bridged, ts.tentative_dropped);
  s += fmt::format("estimated id switches: {} ({} re-found under a new id, {} jumps over a robot's radius)\n",
                   ts.estimated_switches, ts.reacquired, ts.long_jumps);
  if (setup.options.object.kind != gs::ObjectKind::none)
    s += fmt::format("object: found in {} of {} frames\n", cs.object_frames, frames);
  s += fmt::format("robot polarity: {}\n", to_string(cs.polarity));
  s += tracker.camera().corrects_parallax()
           ? fmt::format("positions: corrected for parallax (robots' tops at {} m, the object's at {} m)\n",
                         setup.rig.camera.robot_height_m, setup.rig.camera.object_height_m)
           : "positions: in the table's plane (no intrinsics in rig.toml: not corrected for the robots' height)\n";
  s += rec.lights.empty() ? "lights: no light log (--lights): the recording has no lights.csv, which fit needs\n"
                          : fmt::format("lights: {} changes from {}\n", rec.lights.size(), a.lights);
  write_file_atomic(a.out + "/track_summary.txt", s);
  if (!a.quiet) fmt::print("{}recording: {}\n", s, a.out);
  if (exit_code == 2) throw Error("track: " + stop + " (the recording holds the frames before it: " + a.out + ")");
  if (exit_code == 3)
    fmt::print(stderr, "globalswarm: track: the source stopped early: {} (recording written)\n", stop);
  if (exit_code) gs::cli::set_exit_code(exit_code);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("track", "Track kilobots and the object in a video of the rig into a recording");
  cmd->add_option("source", a->source, "Video file, image pattern (frames/%06d.png), /dev/videoN or a URL")->required();
  cmd->add_option("--rig", a->rig, "rig.toml with the [camera] table")->required();
  cmd->add_option("--out", a->out, "Recording folder to write (robots.csv, object.csv, rig.toml)")->required();
  cmd->add_option("--scenario", a->scenario, "The object's size and pivot from this scenario (e.g. rig-door)");
  cmd->add_option("--lights", a->lights, "The light log (t_s,mask) of the same run, as lights.csv");
  cmd->add_option("--start", a->start_s, "Skip this many seconds from the first frame");
  cmd->add_option("--duration", a->duration_s, "Track this many seconds (default: to the end)");
  cmd->add_option("--time-offset", a->time_offset_s,
                  "Seconds added to the video's times (the first frame's time on the light log's clock)");
  cmd->add_option("--preview", a->preview, "Write frames with the detections, ids and object drawn into DIR");
  cmd->add_option("--preview-every", a->preview_every, "With --preview: every N-th tracked frame (default 30)");
  cmd->add_flag("--quiet", a->quiet, "No progress line or summary");
  cmd->callback([a] { run(*a); });
}

}  // namespace
}  // namespace gs::hardware::vision

GS_REGISTER_COMMAND(track, 63, gs::hardware::vision::setup);
