// SPDX-License-Identifier: MIT
// Running a scenario to the end and writing what happened.
//
// run_scenario() steps a World for scenario.run.duration_s and writes, each file atomically
// (a killed run never leaves a half-written file under its final name):
//   trajectory.csv  one row per run.log_every steps (columns: see kTrajectoryColumns; units in names)
//   robots.csv      step,t_s,id,x_m,y_m,rho every run.robots_every steps
//   scenario.toml   the fully resolved scenario: `globalswarm run DIR/scenario.toml` reproduces it
//   summary.json    steps, simulated and wall seconds, real-time factor, final pose, time per mode,
//                   and the task's own outcome
// Doubles are written in shortest round-trip form, so a value read back is bit-identical.
//
// Other modules watch a run through RunObserver (the renderer draws frames from it live).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario.h"
#include "core/world.h"

namespace gs {

/// The trajectory.csv header, in order. The last column, `light_mask`, holds the mask of lights
/// applied at the step in lights mode and is empty in force mode (files written before it was
/// added lack it; readers treat it as optional).
extern const char* const kTrajectoryColumns;

/// Watches a run. on_step() is called for the start state (step 0) and after every step.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_step(const World& world) = 0;
  /// Called once after the last step, before the run's files are committed.
  virtual void on_finish(const World& world) {}
};

struct RunOptions {
  std::string out_dir;  ///< empty: write no files (in-memory runs for tests and reports)
  bool quiet = false;   ///< no progress line
  std::vector<RunObserver*> observers;
  bool keep_rows = false;  ///< also keep every trajectory row in RunResult::rows
};

/// One row of trajectory.csv, as numbers.
struct TrajectoryRow {
  long step;
  double t_s;
  Mode mode;
  Pose object;
  SwarmStats swarm;
  Vec2 goal_m, u_N;
  int n_contact;
  double torque_input_Nm, torque_contact_Nm, target_theta_rad;
  bool has_line;
  Line line;
  int light_mask = -1;  ///< lights mode: mask applied at this step; -1 (empty cell) in force mode
};
TrajectoryRow trajectory_row(const World& w);

struct RunResult {
  nlohmann::json summary;           ///< what summary.json holds
  std::vector<TrajectoryRow> rows;  ///< when RunOptions::keep_rows
  Pose final_object;
};

/// Runs the scenario to the end. Throws gs::Error on a bad scenario or an unstable simulation.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace gs
