// SPDX-License-Identifier: MIT
// Synthetic camera footage with known truth, for the tracker's tests and benchmark: a simulated
// run (core), filmed through a camera (render/camera_view.h), encoded to H.264 (ffmpeg), and
// scored against the run's own positions.
//
// Why it exists: no licensed video of kilobots with per-robot truth exists, and committing long
// videos is out of the question; every test renders the few seconds it needs.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera_rig.h"
#include "core/scenario.h"
#include "render/camera_model.h"
#include "render/run_reader.h"

namespace gs::hardware::vision::testing {

struct FootageSpec {
  std::string scenario = "rig-door";
  std::vector<std::string> sets;  ///< scenario overrides (run.robots_every is set from fps)
  double run_s = 110;             ///< simulated seconds
  double start_s = 100, duration_s = 10;
  double fps = 30;
  render::OverheadCameraDef camera;  ///< size, pose, distortion
  int crf = 18;
};

struct Footage {
  std::string dir;    ///< run/, rig.toml, video.mp4
  std::string video;  ///< the mp4
  std::string rig_toml;
  CameraRig camera;
  render::RunData run;
  Scenario scenario;
  std::vector<double> frame_t_s;  ///< the run's time at each video frame
  std::vector<unsigned> frame_mask;
  double render_s = 0;  ///< wall seconds spent rendering and encoding
};

/// Runs, renders and encodes into `dir` (created). Throws gs::Error on failure.
Footage make_footage(const FootageSpec& spec, const std::string& dir);

/// Scores of tracked robots against the truth, per frame (greedy one-to-one matching within
/// match_m: robots are at least a diameter apart, so nearest-first is unambiguous).
struct Score {
  long truth = 0, reported = 0, matched = 0, id_switches = 0;
  double sum_sq_m2 = 0, max_err_m = 0;
  long object_frames = 0;
  double object_max_pos_m = 0, object_max_deg = 0, object_sum_sq_m2 = 0, object_sum_sq_deg2 = 0;
  double recall() const { return truth ? double(matched) / double(truth) : 0; }
  double precision() const { return reported ? double(matched) / double(reported) : 0; }
  double rms_m() const { return matched ? std::sqrt(sum_sq_m2 / double(matched)) : 0; }
  double switches_per_10k() const { return truth ? 1e4 * double(id_switches) / double(truth) : 0; }
};

class Scorer {
 public:
  explicit Scorer(double match_m = 0.012) : match_m_(match_m) {}
  /// One frame: the run's robots and object at that frame, the tracker's output.
  void frame(const std::vector<render::RobotSample>& truth, const std::vector<std::pair<int, cv::Point2d>>& tracked,
             bool has_object_truth, double ox, double oy, double otheta, bool has_object, double tx, double ty,
             double ttheta);
  const Score& score() const { return s_; }

 private:
  double match_m_;
  Score s_;
  std::vector<int> last_id_;
};

/// The run's row (object pose, mask) at time t.
const render::FrameRecord& row_at(const render::RunData& run, double t_s);

}  // namespace gs::hardware::vision::testing
