// SPDX-License-Identifier: MIT
// Internal to fit/: stage 2's pushing windows, cut from a recording, and the replay of one window
// in the simulator at a trial ground friction. fit/object_stage.cpp fits the friction to these
// replays. Units: metres, seconds, radians; frictions are dimensionless.
//
// Why windows and not the whole recording: a replay drifts from the recording as the robots'
// heading noise (which the replay leaves out) accumulates, so each replay starts again from the
// recorded state, runs for one window (FitOptions::push_window_s) and is compared over it only.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "core/calibration.h"
#include "core/geometry.h"
#include "core/recording.h"
#include "core/scenario.h"
#include "fit/fit.h"
#include "fit/tracks.h"

namespace gs::fit::detail {

/// One window of the recording in which the swarm pushed the object: what its replay starts from
/// and what it is compared with. Times are recording times (s).
struct PushWindow {
  double t0 = 0, t1 = 0;                            ///< the window, t1 = t0 + push_window_s
  std::vector<Vec2> starts, vels;                   ///< robots replayed: positions (m), velocities (m/s) at t0
  Pose obj0;                                        ///< the object's recorded pose at t0
  std::vector<double> t_rec;                        ///< recorded object sample times after the settling time
  std::vector<Pose> rec;                            ///< recorded object poses at t_rec
  Pose rec_settle;                                  ///< recorded pose at t0 + settle_s
  std::vector<std::pair<double, unsigned>> lights;  ///< (t_s, mask) changes inside, the first at t0
};

/// The simulator set up to replay windows: the recording's rig, Coulomb ground friction on the
/// object, the robots with stage 1's speed and response time, no heading noise and no Brownian
/// force (the replay is deterministic), and the residuals' scale.
struct WindowReplay {
  Scenario sc;
  double half_l = 1;    ///< half the object's length (m): weights the angle residual
  double settle_s = 1;  ///< replay time before residuals count (the velocities settle)

  /// Simulates window `w` with ground friction `mu` and writes 3 residuals per recorded sample
  /// into r (x and y in m, the angle times half_l): the replay's displacement from its pose at
  /// t0 + settle_s minus the recording's, each component's mean over the window projected out.
  /// The simulated object poses at the recorded times are appended to *sim when it is given.
  void run(const PushWindow& w, double mu, double* r, std::vector<Pose>* sim = nullptr) const;
};

/// The replay set up from `base` (masses, contact coefficients, object kind) as the rig of `rec`
/// with the robot values of `cal` (which must hold speed_mps and response_time_s).
WindowReplay window_replay(const Recording& rec, const Scenario& base, const Calibration& cal, double settle_s);

/// The pushing windows: consecutive windows of opt.push_window_s from the recording's first
/// object sample in which the object moved at least opt.min_push_m after the settling time, with
/// at least 3 object samples to compare and at least one robot that can take part in the push.
std::vector<PushWindow> pushing_windows(const Recording& rec, const std::map<int, Track>& tracks,
                                        const WindowReplay& rp, const FitOptions& opt);

}  // namespace gs::fit::detail
