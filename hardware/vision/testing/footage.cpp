// SPDX-License-Identifier: MIT
#include "hardware/vision/testing/footage.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/recording.h"
#include "core/run.h"
#include "render/camera_footage.h"
#include "render/camera_view.h"
#include "render/video_pipe.h"

namespace gs::hardware::vision::testing {

Footage make_footage(const FootageSpec& spec, const std::string& dir) {
  Footage f;
  f.dir = dir;
  make_dirs(dir);
  std::vector<std::string> sets = spec.sets;
  sets.push_back("run.duration_s=" + std::to_string(spec.run_s));
  {
    const Scenario probe = load_scenario(spec.scenario, sets);
    const long every = std::max(1L, std::lround(1.0 / (spec.fps * probe.physics.dt_s)));
    sets.push_back("run.robots_every=" + std::to_string(every));
  }
  f.scenario = load_scenario(spec.scenario, sets);
  RunOptions ro;
  ro.out_dir = dir + "/run";
  ro.quiet = true;
  run_scenario(f.scenario, ro);
  f.run = render::load_run(ro.out_dir);
  f.camera = render::overhead_camera(f.scenario.rig, spec.camera);
  const render::CameraFootage footage(f.run, f.scenario, spec.fps, spec.start_s, spec.duration_s);
  render::CameraView view(f.camera, footage.geometry());
  f.video = dir + "/video.mp4";
  render::VideoPipeOptions vo;
  vo.fps = spec.fps;
  vo.crf = spec.crf;
  const auto t0 = std::chrono::steady_clock::now();
  {
    render::VideoPipe pipe(f.video, view.width(), view.height(), vo);
    for (long k = 0; k < footage.frames(); ++k) {
      const render::CameraScene s = footage.scene(k);
      pipe.write(view.render(s));
      f.frame_t_s.push_back(footage.time_s(k));
      f.frame_mask.push_back(s.light_mask);
    }
    pipe.finish();
  }
  f.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordingRig rig;
  rig.rig = f.scenario.rig;
  rig.robot_radius_m = f.scenario.robots.radius_m;
  rig.camera_hz = spec.fps;
  rig.camera = f.camera;
  f.rig_toml = dir + "/rig.toml";
  write_recording_rig(f.rig_toml, rig);
  return f;
}

const render::FrameRecord& row_at(const render::RunData& run, double t) {
  const auto& rows = run.rows;
  auto it = std::upper_bound(rows.begin(), rows.end(), t + 1e-6,
                             [](double v, const render::FrameRecord& r) { return v < r.t_s; });
  return it == rows.begin() ? rows.front() : *(it - 1);
}

void Scorer::frame(const std::vector<render::RobotSample>& truth,
                   const std::vector<std::pair<int, cv::Point2d>>& tracked, bool has_object_truth, double ox, double oy,
                   double otheta, bool has_object, double tx, double ty, double ttheta) {
  if (last_id_.size() < truth.size()) last_id_.resize(truth.size(), -1);
  std::vector<char> used(tracked.size(), 0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    int best = -1;
    double bd = match_m_;
    for (std::size_t j = 0; j < tracked.size(); ++j) {
      if (used[j]) continue;
      const double e = std::hypot(tracked[j].second.x - truth[i].x_m, tracked[j].second.y - truth[i].y_m);
      if (e < bd) bd = e, best = int(j);
    }
    if (best < 0) continue;
    used[std::size_t(best)] = 1;
    ++s_.matched;
    s_.sum_sq_m2 += bd * bd;
    s_.max_err_m = std::max(s_.max_err_m, bd);
    const int id = tracked[std::size_t(best)].first;
    if (last_id_[i] >= 0 && last_id_[i] != id) ++s_.id_switches;
    last_id_[i] = id;
  }
  s_.truth += long(truth.size());
  s_.reported += long(tracked.size());
  if (has_object_truth && has_object) {
    const double ep = std::hypot(tx - ox, ty - oy);
    const double ea = std::abs(std::remainder(ttheta - otheta, 2 * M_PI)) * 180 / M_PI;
    ++s_.object_frames;
    s_.object_max_pos_m = std::max(s_.object_max_pos_m, ep);
    s_.object_max_deg = std::max(s_.object_max_deg, ea);
    s_.object_sum_sq_m2 += ep * ep;
    s_.object_sum_sq_deg2 += ea * ea;
  }
}

}  // namespace gs::hardware::vision::testing
