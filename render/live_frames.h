// SPDX-License-Identifier: MIT
// gs::render::LiveFrameObserver: renders frames while a run steps (`globalswarm run --frames`).
//
// It builds each scene through build_scene() from exactly the records the run writes to
// trajectory.csv and robots.csv, so replaying the saved run gives the same pixels. Frames are
// numbered frame_000000.png, ... and written by a PngWriterPool while the simulation goes on.
#pragma once

#include <memory>
#include <string>

#include "core/run.h"
#include "render/png_pool.h"
#include "render/renderer.h"
#include "render/run_scene.h"

namespace gs::render {

struct LiveFrameOptions {
  std::string frames_dir;  ///< created if missing
  long every_steps = 2;    ///< a frame every N steps (30 frames/s of simulated time at dt = 1/60)
  ViewSettings view;
  GlBackend backend = GlBackend::automatic;
  int zlib_level = kFrameZlibLevel;
  int threads = 0;  ///< PNG threads; 0 = one per core
};

/// Frame stride in steps for `fps` frames per simulated second: round(1 / (fps dt)), at least 1.
long frame_stride_steps(double fps, double dt_s);

/// Makes the scenario save what replaying the frames needs: the robots.csv and trajectory.csv
/// strides are reduced to divide the frame stride.
void prepare_for_frames(gs::Scenario& scenario, long every_steps);

class LiveFrameObserver : public gs::RunObserver {
 public:
  LiveFrameObserver(const gs::Scenario& scenario, const LiveFrameOptions& options);
  void on_step(const gs::World& world) override;
  void on_finish(const gs::World& world) override;
  long frames() const { return frames_; }

 private:
  LiveFrameOptions opt_;
  SceneGeometry geometry_;
  Trails trails_;
  Renderer renderer_;
  PngWriterPool pool_;
  long frames_ = 0;
};

/// "frame_000042.png"
std::string frame_file_name(long index);

}  // namespace gs::render
