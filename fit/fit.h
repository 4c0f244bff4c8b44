// SPDX-License-Identifier: MIT
// gs::fit: calibrating the kilobot model to a recording, in two stages. Contacts make a cost
// non-smooth in every parameter that acts through them, so the robots' own parameters come first
// from free motion (a smooth problem), and the object's friction second, alone, with them fixed.
//
// Stage 1 (robots, smooth): free-motion segments, i.e. stretches (at most free_window_s long) in which
// a robot stays away from the walls, the other robots and the object, whatever the lights do in
// them: a closed loop's lights switch every second or so. Within a segment the model is the
// simulator's discrete response (core/kilobot.h; Box2D steps of dt, semi-implicit Euler), in
// closed form between the knots (the recorded times and every light change) with each interval's
// heading toward the lit lights taken at its start: over a time L with heading h, v / s relaxes to
// h by exp(-L / tau) and the transient's amplitude is dt / (exp(dt / tau) - 1) (about tau - dt / 2).
// The segment's unknown start position and start velocity are projected out (the dynamics are
// linear in the velocity), leaving speed s and response time tau for Ceres (autodiff, Huber loss,
// bounds). On free stretches that positions' fit only starts the final one, on the segments'
// innovations (fit/innovations.h: a Kalman filter's one-step prediction errors, unbiased in a
// closed loop whose lights react to the robots' noise). sd: the larger of the DENSE_SVD covariance
// scaled by the residual variance and a cluster-robust (sandwich) covariance with the segments
// as clusters.
//
// Stage 2 (object, non-smooth): pushing segments are replayed in the Box2D simulator from the
// recorded robot and object states with the recorded lights, robot parameters fixed; the
// object's ground friction mu is fitted by a coarse grid and then Ceres with central numeric
// differences at a relative step of 1e-2 (a float32 simulator: 1e-6 gives zero derivatives) and
// a Huber loss per window. Replays are memoized per (window, mu) and run on FitOptions::jobs
// threads; the result does not depend on the thread count.
#pragma once

#include <string>
#include <vector>

#include "core/calibration.h"
#include "core/recording.h"
#include "core/scenario.h"

namespace gs::fit {

struct FitOptions {
  // stage 1: segment selection
  // Light-change segments instead of free stretches (`fit --change-segments`): each light change
  // after a steady phase, fitted on positions. Only for a slow light program, when the recording
  // has enough of them (else free stretches). Their sd has no cluster-robust part and is too small
  // (truth within 2 sd in 3-4 of 10 slow-program recordings of the virtual rig, against 10 of 10
  // for free stretches: fit/README.md), so free stretches are the default for every recording.
  bool change_segments = false;
  double window_s = 4.0;          ///< light-change segments: after each light change, s
  double pre_s = 1.0;             ///< light-change segments: steady motion before the change included, s
  double min_prev_phase_s = 2.5;  ///< light-change segments: the previous light phase must last this long, s
  // free stretches through any light history (the default; the innovations' fit, fit/innovations.h)
  double free_window_s = 10.0;  ///< a free stretch is cut into segments of at most this long, s
  double min_free_s = 1.5;      ///< shorter free stretches are left out, s
  double max_gap_s = 0.5;       ///< a robot undetected for longer ends its free stretch, s
  /// Least gap to the walls and between robots' rims in a free stretch, m: checked at every
  /// sample, and at 1 cm/s two robots 1 cm apart cannot touch between two frames (the closed
  /// loop gathers the swarm, so 3 cm leaves few free stretches).
  double free_clearance_m = 0.01;
  // both
  double wall_clearance_m = 0.03;   ///< beyond the robot's radius
  double robot_clearance_m = 0.03;  ///< between robots' rims
  double object_clearance_m = 0.05;
  double outlier_m = 0.02;    ///< detections this far from their neighbours' median are dropped
  double min_coverage = 0.6;  ///< fraction of the segment's frames that must be present
  long min_samples = 40;      ///< stage 1 needs at least this many position samples
  int min_segments = 4;
  /// The simulator step the calibration is for, s (0 = the base scenario's physics.dt_s): stage 1
  /// models the simulator's discrete response (see SegmentCost in robot_stage.cpp), not the continuous one.
  double sim_dt_s = 0;
  /// Time from a change's row in lights.csv to the robots feeling it, s (0 = none): a rig's relay
  /// and host latency; the virtual rig lights a mask one physics step (1/60 s) after its frame.
  double light_delay_s = 0;
  double huber_k = 3.0;      ///< Huber threshold, in residual sds (stage 1 and stage 2)
  double max_rel_sd = 0.25;  ///< larger relative sd: "not identifiable"
  // stage 2
  bool fit_object = true;
  double push_window_s = 5.0;
  double settle_s = 1.0;      ///< replay time before residuals count (velocities settle)
  double min_push_m = 0.002;  ///< the object must move this far in a pushing window (after settle_s, mean poses of the
                              ///< first and last second)
  double step_rel = 1e-2;     ///< numeric differentiation relative step
  /// Threads for stage 1's segment selection and stage 2's window replays (0 = the hardware's
  /// threads). The result does not depend on it: the parts are joined and summed in order, and
  /// Ceres runs on one thread.
  int jobs = 0;
  // report
  double replay_s = 0;  ///< replay this much of the recording with the fit (0 = none)
  /// The last holdout_s seconds of the recording are left out of the fit and replayed by the
  /// predictive check (check_prediction), in windows of holdout_window_s (0 = one window), each
  /// from the recorded state at its start: how far ahead the calibration predicts data it did not see.
  double holdout_s = 0;
  double holdout_window_s = 0;
};

/// The whole recording replayed in the simulator with the fitted parameters: the recorded start
/// positions (and object pose), the recorded light sequence, no heading noise. For the report.
struct Replay {
  std::vector<int> ids;                               ///< robots replayed (present at the start)
  std::vector<double> t_s;                            ///< recorded frame times
  std::vector<std::vector<double>> rec_x_m, rec_y_m;  ///< [robot][frame], NaN when not detected
  std::vector<std::vector<double>> sim_x_m, sim_y_m;  ///< [robot][frame]
  std::vector<double> rms_m;                          ///< [frame] RMS of sim - rec over robots
  std::string error;                                  ///< why it stopped early, if it did
  /// The object's recorded (interpolated) and simulated pose per frame, when one was replayed.
  bool has_object = false;
  std::vector<double> rec_obj_x_m, rec_obj_y_m, rec_obj_theta_rad, sim_obj_x_m, sim_obj_y_m, sim_obj_theta_rad;
};

/// One stage-1 segment, for reports.
struct Segment {
  int id = 0;
  double t_change_s = 0;
  unsigned mask_before = 0, mask_after = 0;
  std::vector<double> t_s, x_m, y_m;         ///< recorded
  std::vector<double> model_x_m, model_y_m;  ///< fitted model, offset projected
};

/// A predictive check (`globalswarm fit-check`): a replay compared with the recording over time.
struct PredictionCheck {
  Replay replay;
  std::vector<double> t_s;             ///< from the replay's first frame
  std::vector<double> mean_error_m;    ///< |simulated - recorded swarm mean| (robots detected in the frame)
  std::vector<double> spread_error_m;  ///< simulated - recorded spread (RMS distance to the mean)
  std::vector<double> object_error_m;  ///< |simulated - recorded object position| (with an object)
  std::vector<double> object_angle_error_rad;
  /// Largest mean error within each horizon of `horizons_s`, m.
  std::vector<double> horizons_s, max_mean_error_m;
};

struct FitResult {
  Calibration calibration;
  std::vector<Segment> segments;
  std::vector<double> residuals_m;  ///< stage 1 per-axis residuals
  // stage 2: recorded and replayed object positions of the pushing windows
  std::vector<double> object_t_s, object_x_m, object_y_m, sim_x_m, sim_y_m;
  std::vector<double> object_residuals_m;
  long object_windows = 0;            ///< stage 2 pushing windows
  long object_replays = 0;            ///< window replays simulated (each (window, mu) once)
  std::vector<std::string> messages;  ///< what could not be identified, and why
  Replay replay;                      ///< when FitOptions::replay_s > 0
  /// The predictive check on each held-out window (FitOptions::holdout_s), from its first frame.
  std::vector<PredictionCheck> holdout;
  std::vector<double> holdout_t0_s;        ///< each held-out window's start, recording time
  std::vector<std::string> holdout_notes;  ///< held-out windows that could not be checked, and why
};

/// Fits a recording. `base` supplies what a recording does not hold: robot and object masses,
/// contact coefficients and the object's kind (the built-in "kilobot" scenario by default).
/// Throws gs::Error when stage 1 has too few free-motion samples.
FitResult fit_recording(const Recording& rec, const Scenario& base, const FitOptions& opt = {});

/// Replays a recording with a calibration: the simulator set up as the recording's rig with the
/// calibrated values and no heading noise, from the recorded positions (and object pose) at the
/// first frame at or after t_start_s, under the recorded lights, for replay_s seconds. The object
/// is replayed when the recording has one and `base` has an object (a free rectangle or a door on its pivot).
Replay replay_recording(const Recording& rec, const Scenario& base, const Calibration& cal, double t_start_s,
                        double replay_s);

/// Replays `rec` with `cal` from its first frame for its whole length and measures the prediction
/// errors; throws gs::Error for a recording the replay cannot use (no robots, no lights).
PredictionCheck check_prediction(const Recording& rec, const Scenario& base, const Calibration& cal);

/// The check's one-line summary: robots, span, the largest swarm mean error within each horizon,
/// the errors at the end (and the object's), and why the replay stopped if it did.
std::string check_summary(const PredictionCheck& c);

/// Writes check.csv (t_s and the errors) and index.html (their plots) into dir.
void write_check_report(const std::string& dir, const PredictionCheck& c, const std::string& recording_name);

/// Writes plots (SVG in an HTML page) and CSVs of recorded vs fitted motion and residuals.
void write_report(const std::string& dir, const FitResult& r, const std::string& recording_name);

}  // namespace gs::fit
