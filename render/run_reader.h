// SPDX-License-Identifier: MIT
// Reading a saved run folder (trajectory.csv, robots.csv, scenario.toml) for replay.
//
// Why it exists: `globalswarm render RUN_DIR` must turn a run folder into the same scenes the
// live run drew, and a missing or corrupt folder must fail with one clear message naming the
// file, the line and the column (gs::Error), before any frame is written.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "render/run_scene.h"

namespace gs::render {

struct RobotSnapshot {
  long step = 0;
  double t_s = 0.0;
  std::size_t row = 0;  ///< index of the trajectory row of the same step
  std::vector<RobotSample> robots;
};

struct RunData {
  std::string dir;
  SceneGeometry geometry;
  std::vector<FrameRecord> rows;         ///< trajectory.csv, steps strictly increasing
  std::vector<RobotSnapshot> snapshots;  ///< robots.csv, one per saved step; each frame is one
};

/// Loads and checks a run folder. Throws gs::Error naming the file (and line/column) when the
/// folder, a file or a column is missing, a cell is malformed, steps are out of order, a robots
/// snapshot has the wrong number of robots or has no trajectory row at its step.
RunData load_run(const std::string& dir);

/// Scenes of a run in step order; keeps the trails incrementally (replaying frame i after
/// frame j < i costs only the rows in between).
class ReplayCursor {
 public:
  explicit ReplayCursor(const RunData& run) : run_(run) {}
  Scene scene(std::size_t snapshot_index);

 private:
  const RunData& run_;
  Trails trails_;
  std::size_t next_row_ = 0;
};

/// Index of the snapshot nearest in time to t_s (ties: the earlier one).
std::size_t snapshot_at_time(const RunData& run, double t_s);

}  // namespace gs::render
