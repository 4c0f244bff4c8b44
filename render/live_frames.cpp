// SPDX-License-Identifier: MIT
#include "render/live_frames.h"

#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/run_source.h"

namespace gs::render {

std::string frame_file_name(long index) { return fmt::format("frame_{:06d}.png", index); }

long frame_stride_steps(double fps, double dt_s) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw Error("--fps must be a positive number");
  return std::max(1L, std::lround(1.0 / (fps * dt_s)));
}

void prepare_for_frames(gs::Scenario& s, long every_steps) {
  s.run.robots_every = static_cast<int>(std::gcd(static_cast<long>(s.run.robots_every), every_steps));
  s.run.log_every = static_cast<int>(std::gcd(static_cast<long>(s.run.log_every), every_steps));
}

LiveFrameObserver::LiveFrameObserver(const gs::Scenario& scenario, const LiveFrameOptions& options)
    : opt_(options),
      geometry_(scene_geometry(scenario)),
      renderer_(RendererOptions{options.backend, 4}),
      pool_(options.threads, options.zlib_level) {
  if (opt_.every_steps <= 0) throw Error("frame stride must be positive");
  make_dirs(opt_.frames_dir);
}

void LiveFrameObserver::on_step(const gs::World& world) {
  const FrameRecord rec = frame_record(gs::trajectory_row(world));
  trails_.add(rec, geometry_.trail_every_steps);
  if (rec.step % opt_.every_steps != 0) return;
  const std::vector<RobotSample> robots = robot_samples(world);
  Image img = renderer_.render(build_scene(geometry_, rec, robots, trails_), opt_.view);
  pool_.submit(opt_.frames_dir + "/" + frame_file_name(frames_), std::move(img));
  ++frames_;
}

void LiveFrameObserver::on_finish(const gs::World&) { pool_.finish(); }

}  // namespace gs::render
