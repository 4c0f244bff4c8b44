// SPDX-License-Identifier: MIT
#include "render/cli/camera_render.h"

#include <fmt/format.h>

#include <chrono>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/recording.h"
#include "core/scenario.h"
#include "render/camera_footage.h"
#include "render/camera_view.h"
#include "render/frame_png.h"
#include "render/live_frames.h"
#include "render/run_reader.h"
#include "render/video_pipe.h"
#include "render/view.h"

namespace gs::render::cli {

void render_camera_footage(const CameraRenderArgs& a) {
  const RunData run = load_run(a.run_dir);
  const gs::Scenario sc = load_scenario_file(a.run_dir + "/scenario.toml");
  RecordingRig rig = read_recording_rig(a.camera_rig);
  if (!rig.camera.present) throw Error(a.camera_rig + ": no [camera] table (the camera to render through)");
  CameraRig& cam = rig.camera;
  if (!a.size.empty()) {
    int w = 0, h = 0;
    parse_image_size(a.size, w, h);
    if (cam.image_width_px > 0 && (w != cam.image_width_px || h != cam.image_height_px))
      throw Error(fmt::format("--size {}x{} does not match {}'s camera.image_size_px = [{}, {}]", w, h, a.camera_rig,
                              cam.image_width_px, cam.image_height_px));
    cam.image_width_px = w;
    cam.image_height_px = h;
  }
  if (cam.image_width_px <= 0)
    throw Error(a.camera_rig + ": camera.image_size_px is not given: say the image size with --size WxH");
  const double fps = a.fps > 0 ? a.fps : 30.0;
  const CameraFootage footage(run, sc, fps, a.start_s, a.duration_s);
  CameraView view(cam, footage.geometry());

  make_dirs(a.out);
  // rig.toml: the run's rig and sizes with this camera, as a recording's rig.toml.
  Recording meta;
  meta.rig = rig;
  meta.rig.rig = sc.rig;
  meta.rig.robot_radius_m = sc.robots.radius_m;
  meta.rig.camera_hz = fps;
  meta.rig.object_length_m = footage.geometry().object_length_m;
  meta.rig.object_width_m = footage.geometry().object_width_m;
  std::unique_ptr<VideoPipe> pipe;
  if (!a.video.empty()) {
    VideoPipeOptions vo;
    vo.fps = fps;
    vo.crf = a.crf;
    pipe = std::make_unique<VideoPipe>(a.video, view.width(), view.height(), vo);
  }
  std::string frames_csv = "frame,t_s,light_mask,interpolated\n";
  Progress progress("render camera", footage.frames(), a.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < footage.frames(); ++k) {
    bool interp = false;
    const CameraScene s = footage.scene(k, &interp);
    const Image img = view.render(s);
    if (pipe) pipe->write(img);
    else write_frame_png(a.out + "/" + frame_file_name(k), img, 1);
    frames_csv += fmt::format("{},{},{},{}\n", k, footage.time_s(k), s.light_mask, interp ? 1 : 0);
    progress.update(k + 1);
  }
  if (pipe) pipe->finish();
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file_atomic(a.out + "/frames.csv", frames_csv);
  write_recording_rig(a.out + "/rig.toml", meta.rig);
  if (!a.quiet) {
    const long n = footage.frames(), ni = footage.interpolated_frames();
    fmt::print("{}: {} camera frames ({}x{}, {} frames/s, {:.1f} ms/frame) -> {}{}\n", a.run_dir, n, view.width(),
               view.height(), fps, 1e3 * wall / double(n), a.out, a.video.empty() ? "" : ", video " + a.video);
    if (ni > 0)
      fmt::print(
          "note: {} of {} frames show robots interpolated linearly between saved snapshots (robots.csv every "
          "{:.4g} s); set run.robots_every for a snapshot at every frame\n",
          ni, n, run.snapshots.size() > 1 ? run.snapshots[1].t_s - run.snapshots[0].t_s : 0.0);
    else fmt::print("note: every frame shows a saved robot snapshot (no interpolation)\n");
  }
}

}  // namespace gs::render::cli
