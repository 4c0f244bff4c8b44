// SPDX-License-Identifier: MIT
// `globalswarm render RUN_DIR`: frames, a video or a contact sheet from a saved run.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <regex>

#include "core/atomic_file.h"
#include "core/cli/registry.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/progress.h"
#include "render/cli/camera_render.h"
#include "render/live_frames.h"
#include "render/png_pool.h"
#include "render/renderer.h"
#include "render/run_reader.h"
#include "render/sheet.h"
#include "render/video_pipe.h"

namespace gs::render::cli {

namespace {

struct RenderArgs {
  std::string run_dir, out, size, gl = "auto", video, sheet;
  long every = 1;
  double fps = 0.0;
  int zlib = kFrameZlibLevel, threads = 0, columns = 0;
  bool quiet = false;
  std::string camera_rig;  // --camera-rig: the overhead camera's footage instead (cli/camera_render.h)
  double start_s = 0, duration_s = -1;
};

/// Removes frame_NNNNNN.png files numbered `count` or higher left by an earlier, longer render.
void remove_stale_frames(const std::string& dir, long count) {
  static const std::regex name(R"(frame_(\d{6,})\.png)");
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name) && std::stol(m[1].str()) >= count) std::filesystem::remove(e.path(), ec);
  }
}

void run_sheet(const RenderArgs& a, const RunData& run, Renderer& renderer) {
  ViewSettings view;
  view.width_px = 640;
  view.height_px = 360;
  if (!a.size.empty()) parse_image_size(a.size, view.width_px, view.height_px);
  view.draw_text = false;  // each tile is labelled with its time instead
  const std::vector<double> times = parse_times(a.sheet);
  const double t_end = run.snapshots.back().t_s;
  std::vector<SheetTile> tiles;
  ReplayCursor cursor(run);
  for (double t : times) {
    if (t > t_end + 1e-9) {
      throw Error(fmt::format("--sheet: time {} s is after the last saved frame ({} s) of {}", t, t_end, a.run_dir));
    }
    const std::size_t i = snapshot_at_time(run, t);
    tiles.push_back({renderer.render(cursor.scene(i), view), fmt::format("t = {:.1f} s", run.snapshots[i].t_s)});
  }
  SheetOptions so;
  so.columns = a.columns;
  const Image sheet = compose_sheet(tiles, so);
  const std::filesystem::path out(a.out);
  if (out.has_parent_path()) make_dirs(out.parent_path().string());
  write_frame_png(a.out, sheet, 6);  // one image: spend the time on a smaller file
  if (!a.quiet)
    fmt::print("{}: {} frames at t = {} -> {} ({}x{})\n", a.run_dir, tiles.size(), a.sheet, a.out, sheet.width,
               sheet.height);
}

/// The video's frame rate: --fps, else real time (the simulated time between rendered frames).
double video_fps(const RenderArgs& a, const RunData& run, const std::vector<std::size_t>& picks) {
  if (a.fps > 0.0) return a.fps;
  if (picks.size() < 2) return 30.0;
  const double dt =
      (run.snapshots[picks.back()].t_s - run.snapshots[picks.front()].t_s) / static_cast<double>(picks.size() - 1);
  return dt > 0.0 ? std::clamp(1.0 / dt, 1.0, 60.0) : 30.0;
}

/// Frames to --out as PNGs, and with --video the same frames piped to ffmpeg as raw RGB (no PNG
/// is written for the video: without --out there are none at all).
void run_frames(const RenderArgs& a, const RunData& run, Renderer& renderer) {
  ViewSettings view;
  if (!a.size.empty()) parse_image_size(a.size, view.width_px, view.height_px);
  if (a.every < 1) throw Error("--every must be at least 1");
  const bool frames = !a.out.empty();
  if (frames) make_dirs(a.out);
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < run.snapshots.size(); i += static_cast<std::size_t>(a.every)) picks.push_back(i);
  std::unique_ptr<VideoPipe> video;
  if (!a.video.empty()) {
    VideoPipeOptions vo;
    vo.fps = video_fps(a, run, picks);
    vo.crf = 20;
    video = std::make_unique<VideoPipe>(a.video, view.width_px, view.height_px, vo);
  }
  Progress progress("render", static_cast<long>(picks.size()), a.quiet);
  ReplayCursor cursor(run);
  {
    PngWriterPool pool(a.threads, a.zlib);
    long n = 0;
    for (std::size_t i : picks) {
      Image img = renderer.render(cursor.scene(i), view);
      if (video) video->write(img);
      if (frames) pool.submit(a.out + "/" + frame_file_name(n), std::move(img));
      progress.update(++n);
    }
    pool.finish();
    progress.finish();
  }
  if (video) video->finish();
  const long count = static_cast<long>(picks.size());
  if (frames) remove_stale_frames(a.out, count);
  if (!a.quiet) {
    fmt::print("{}: {} frames ({}x{}, {}) -> {}{}\n", a.run_dir, count, view.width_px, view.height_px,
               renderer.description(), frames ? a.out : "no PNGs", a.video.empty() ? "" : ", video " + a.video);
  }
}

void setup(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render a saved run to PNG frames, an MP4 video or a contact sheet");
  cmd->add_option("run_dir", a->run_dir, "Run folder (trajectory.csv, robots.csv, scenario.toml)")->required();
  cmd->add_option("--out", a->out,
                  "Frames folder (frame_000000.png, ...), or the sheet PNG with --sheet (optional with --video)");
  cmd->add_option("--every", a->every, "Render every N-th saved robots snapshot (default 1)");
  cmd->add_option("--size", a->size, "Image (or, with --sheet, tile) size WxH (default 1280x720; tiles 640x360)");
  cmd->add_option("--gl", a->gl, "OpenGL backend: auto (OSMesa, else EGL), osmesa or egl")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  cmd->add_option("--video", a->video, "Encode an H.264 MP4: the frames piped to ffmpeg as raw RGB, no PNG per frame");
  cmd->add_option("--fps", a->fps, "Video frame rate (default: real time, from the frames' simulated times)");
  cmd->add_option("--sheet", a->sheet, "Contact sheet of the frames nearest to these simulated times: t1,t2,...");
  cmd->add_option("--columns", a->columns, "Contact sheet columns (default: one row up to 4 frames)");
  cmd->add_option("--zlib", a->zlib, "PNG zlib level of frames, 0-9 (default 3)")->check(CLI::Range(0, 9));
  cmd->add_option("--threads", a->threads, "PNG encoding threads (default: one per core)");
  cmd->add_flag("--quiet", a->quiet, "No progress line or summary");
  cmd->add_option("--camera-rig", a->camera_rig,
                  "Film the run through the overhead camera of this rig.toml ([camera]); --fps default 30");
  cmd->add_option("--start", a->start_s, "With --camera-rig: start this many seconds after the first snapshot");
  cmd->add_option("--duration", a->duration_s, "With --camera-rig: seconds of footage (default: to the end)");
  cmd->callback([a] {
    if (a->out.empty() && (a->video.empty() || !a->sheet.empty() || !a->camera_rig.empty()))
      throw Error("render: --out is required (it may be left out only with --video)");
    if (!a->camera_rig.empty()) {
      if (!a->sheet.empty()) throw Error("--camera-rig and --sheet cannot be combined");
      return render_camera_footage(
          {a->run_dir, a->camera_rig, a->out, a->video, a->size, a->fps, a->start_s, a->duration_s, 18, a->quiet});
    }
    const RunData run = load_run(a->run_dir);  // fails before any output on a bad folder
    Renderer renderer(RendererOptions{parse_gl_backend(a->gl), 4});
    if (!a->sheet.empty()) {
      if (!a->video.empty()) throw Error("--video and --sheet cannot be combined");
      run_sheet(*a, run, renderer);
    } else {
      run_frames(*a, run, renderer);
    }
  });
}

}  // namespace
}  // namespace gs::render::cli

GS_REGISTER_COMMAND(render, 20, gs::render::cli::setup);
