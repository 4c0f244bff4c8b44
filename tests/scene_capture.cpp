// SPDX-License-Identifier: MIT
#include "tests/scene_capture.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/run_source.h"

namespace gs::tests {

namespace {

class SceneCapture : public gs::RunObserver {
 public:
  SceneCapture(const gs::Scenario& s, std::vector<long> steps)
      : geometry_(render::scene_geometry(s)), steps_(std::move(steps)) {}

  void on_step(const gs::World& world) override {
    const render::FrameRecord rec = render::frame_record(gs::trajectory_row(world));
    trails_.add(rec, geometry_.trail_every_steps);
    if (!std::binary_search(steps_.begin(), steps_.end(), rec.step)) return;
    const std::vector<render::RobotSample> robots = render::robot_samples(world);
    out_.push_back({rec.step, rec.t_s, rec.n_contact, rec.mode, render::build_scene(geometry_, rec, robots, trails_)});
  }

  std::vector<CapturedScene> take() { return std::move(out_); }

 private:
  render::SceneGeometry geometry_;
  render::Trails trails_;
  std::vector<long> steps_;
  std::vector<CapturedScene> out_;
};

}  // namespace

long step_at(const gs::Scenario& s, double t_s) { return std::lround(t_s / s.physics.dt_s); }

std::vector<CapturedScene> capture_scenes(gs::Scenario s, std::vector<long> steps) {
  if (steps.empty()) throw Error("capture_scenes: no steps");
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  if (steps.front() < 0) throw Error("capture_scenes: negative step");
  s.run.duration_s = static_cast<double>(steps.back()) * s.physics.dt_s;
  SceneCapture capture(s, steps);
  gs::RunOptions options;
  options.quiet = true;
  options.observers = {&capture};
  gs::run_scenario(s, options);
  auto out = capture.take();
  if (out.size() != steps.size()) throw Error("capture_scenes: the run did not reach every step");
  return out;
}

}  // namespace gs::tests
