// SPDX-License-Identifier: MIT
// `globalswarm run ... --frames [--fps 30] [--size 1280x720] [--gl auto|osmesa|egl]`: frames drawn
// live into RUN_DIR/frames/ through core's run extension hook (core/cli/run_command.h).
#include <CLI/CLI.hpp>

#include <memory>

#include "core/cli/run_command.h"
#include "core/error.h"
#include "render/live_frames.h"

namespace gs::render::cli {
namespace {

// The hook takes plain function pointers, so the parsed options of the one `run` command of
// this process live here. They are written only by CLI11 while parsing.
struct FrameArgs {
  bool frames = false;
  double fps = 30.0;
  std::string size = "1280x720";
  std::string gl = "auto";
  int zlib = kFrameZlibLevel;
};
FrameArgs& args() {
  static FrameArgs a;
  return a;
}

void add_options(CLI::App& run) {
  FrameArgs& a = args();
  run.add_flag("--frames", a.frames, "Render frames live into OUT/frames/ (frame_000000.png, ...)");
  run.add_option("--fps", a.fps, "Frames per simulated second with --frames (default 30)");
  run.add_option("--size", a.size, "Frame size WxH with --frames (default 1280x720)");
  run.add_option("--gl", a.gl, "OpenGL backend for --frames: auto, osmesa or egl")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  run.add_option("--frames-zlib", a.zlib, "PNG zlib level of the frames (default 3)")->check(CLI::Range(0, 9));
}

void prepare(gs::Scenario& s) {
  if (!args().frames) return;
  prepare_for_frames(s, frame_stride_steps(args().fps, s.physics.dt_s));
}

std::unique_ptr<gs::RunObserver> make_observer(const gs::Scenario& s, const std::string& out_dir) {
  const FrameArgs& a = args();
  if (!a.frames) return nullptr;
  LiveFrameOptions o;
  o.frames_dir = out_dir + "/frames";
  o.every_steps = frame_stride_steps(a.fps, s.physics.dt_s);
  parse_image_size(a.size, o.view.width_px, o.view.height_px);
  o.backend = parse_gl_backend(a.gl);
  o.zlib_level = a.zlib;
  return std::make_unique<LiveFrameObserver>(s, o);
}

struct Registrar {
  Registrar() { gs::cli::register_run_extension({add_options, prepare, make_observer}); }
};
const Registrar registrar;

}  // namespace
}  // namespace gs::render::cli
