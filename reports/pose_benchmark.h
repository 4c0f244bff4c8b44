// SPDX-License-Identifier: MIT
// The pose benchmark in the report: a success map of the goals and a table comparing the pose
// controllers, from finished benchmark sweeps or from the report's own subset of the goals.
//
// Why it exists: the paper shows pose control on one goal; the benchmark sweeps
// (core/sweep/examples/pose_benchmark*.toml: 48 goals drawn uniformly, two start poses, two noise
// levels) say how often each controller holds its goal, and where and why it fails. A sweep of
// 288 runs takes far longer than a report, so the report reads finished sweep folders
// (`report --pose-benchmark DIR[,DIR...]`) and, without them, runs the first goals of the
// benchmark's list itself, from the preset's start without noise, and says so.
//
// One rule for every controller (core/outcome.h): a run succeeds when its goal is held (the
// object's centre within 1 m of the goal on each world axis and its axis within 5°, for 30 s
// without a break); a run that never holds it failed, against a wall, with the swarm split, or by
// timeout.
//
// What a sweep folder must hold (the columns read, all from the benchmark's [outputs]):
//   runs.csv            status; the goal: controller.<table>.x_m, .y_m, .theta_rad (else the
//                       base scenario's goal); the start: object.x_m, .y_m, .theta_rad (else the
//                       base's); noise.brownian_force_N (else the base's); outcome.held,
//                       outcome.time_to_goal_s, outcome.final_dx_m, outcome.final_dy_m,
//                       outcome.final_angle_error_deg, outcome.failure_wall, outcome.failure_split,
//                       outcome.failure_timeout; simulated_s if present
//   base_scenario.toml  the controller (its type, and controller.pose.variant), the workspace,
//                       the object and the run's length
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.h"
#include "reports/claims.h"
#include "reports/plot/figure.h"

namespace gs::reports {

/// One run of the benchmark.
struct PoseBenchmarkRun {
  Pose goal, start;    ///< m, m, rad (the goal's major-axis angle)
  double noise_N = 0;  ///< Brownian force per robot
  bool ok = true;      ///< the run finished (runs.csv status "ok"); a run that failed to run is an error
  bool held = false;
  double time_to_goal_s = std::numeric_limits<double>::quiet_NaN();  ///< the start of the hold
  double final_dx_m = 0, final_dy_m = 0, final_angle_error_deg = 0;
  std::string failure;  ///< "wall", "split", "timeout"; empty when held or not ok
  double simulated_s = std::numeric_limits<double>::quiet_NaN();
};

/// One controller's runs: a sweep folder, or the report's subset.
struct PoseBenchmarkSet {
  std::string controller;            ///< "Alg. 1 (pose-naive)", "Alg. 2 as printed", "pose, variant \"extended\""
  std::string type;                  ///< controller.type: "pose" or "pose-naive"
  std::string variant;               ///< controller.pose.variant for "pose"; empty for "pose-naive"
  std::string source;                ///< the sweep folder read, or "runs/pose_goal_*" (the report's subset)
  Pose preset_start;                 ///< the base scenario's start pose
  double width_m = 0, height_m = 0;  ///< the workspace
  double object_length_m = 0, object_width_m = 0;  ///< the object's rectangle
  double duration_s = 0;                           ///< the runs' limit
  std::vector<PoseBenchmarkRun> runs;
};

/// The start poses and noise levels of a set's runs, each once, in the order the runs first
/// show them (poses equal within 1e-9).
struct PoseBenchmarkGroups {
  std::vector<Pose> starts;
  std::vector<double> noises_N;
};
PoseBenchmarkGroups pose_benchmark_groups(const PoseBenchmarkSet& set);
/// Two poses equal within 1e-9 (m, rad): the same start of a sweep.
bool same_pose(const Pose& a, const Pose& b);

/// The sweep folders `arg` names: a comma-separated list, each a sweep folder (it holds runs.csv)
/// or a folder whose sub-folders with a runs.csv are taken, in name order. Throws gs::Error naming
/// an entry that is neither, or when none is found.
std::vector<std::string> pose_benchmark_dirs(const std::string& arg);

/// Reads a finished benchmark sweep (the columns above). Throws gs::Error naming the file, the
/// line and the column of a missing column or a malformed cell.
PoseBenchmarkSet read_pose_benchmark_sweep(const std::string& dir);

/// The runs of the report's own subset: the first `goals` goals of the benchmark's goal list
/// (core/sweep/examples/pose_benchmark.toml, embedded), each run as the benchmark runs it from
/// its first start pose and first noise level (the preset's start, no noise), with the sweep's
/// settings and seed; `duration_s` > 0 shortens them. Folder names pose_goal_01, ...
std::vector<ClaimRun> pose_subset_runs(int goals, double duration_s);

/// The subset read back from its run folders under runs_dir (summary.json).
PoseBenchmarkSet read_pose_subset(const std::string& runs_dir, const std::vector<ClaimRun>& runs);

/// The table: per set, one row per start pose and noise level, then (with more than one start)
/// one per noise level over every start, and (with more than one noise level) one over all its
/// runs:
/// {"controller", "start", "noise_N", "runs", "held", "success": {"value", "lo", "hi", "n"},
///  "time_to_goal_s": {"median", "p90", "n"}, "final_axis_error_m": {"median", "p90", "max"},
///  "final_angle_error_deg": {"median", "p90", "max"}, "failures": {"wall", "split", "timeout"},
///  "errors", "simulated_s"}. Quantiles are nearest-rank; success is Wilson's interval at level.
nlohmann::json pose_benchmark_table(const std::vector<PoseBenchmarkSet>& sets, double level);

/// The success map: one panel per set, start pose and noise level; each goal at its position with
/// a short segment along its angle, coloured by its time to goal (four bins of the runs' limit),
/// or marked by its failure's cause; the start pose's object outline and the walls.
plot::Figure pose_success_map(const std::vector<PoseBenchmarkSet>& sets);

/// Every run of the sets as CSV (one row per run: controller_type, variant, start, noise, goal,
/// outcome; no cell needs quoting).
std::string pose_benchmark_runs_csv(const std::vector<PoseBenchmarkSet>& sets);

/// core/sweep/examples/pose_benchmark.toml, embedded at build time.
const char* pose_benchmark_toml();

}  // namespace gs::reports
