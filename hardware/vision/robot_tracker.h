// SPDX-License-Identifier: MIT
// RobotTracker: one id per kilobot through a run, from per-frame detections on the table.
//
// Why it exists: a recording's robots.csv needs the same id for the same robot in every frame
// (the fit follows each robot's track). Kilobots move at most about 1 cm/s, slower than the
// camera's frame rate by far, so a constant-velocity prediction (an alpha-beta filter, speed
// capped) and an optimal assignment between the predictions and the detections keep the ids:
// the assignment maximises sum(gate^2 - d^2) over pairs within the gate, which is the least
// total squared distance with a fixed cost for every robot left unmatched. It is solved as a
// maximum-weight matching by LEMON (Debian liblemon-dev, MaxWeightedMatching): a maintained
// library, and unlike dlib's max_cost_assignment (libdlib-dev, which takes a square integer
// matrix and brings in 120 MB of dlib data and headers) it takes the sparse, rectangular,
// gated problem as it is.
//   * A robot unseen for less than hide_s keeps its id (coasting on its prediction); after
//     that its track is lost.
//   * A new track needs confirm_hits detections before it gets an id, so a single spurious
//     detection makes no robot.
//   * The summary's "estimated id switches" counts events that usually are one: a new track
//     confirmed within two robot diameters of a track lost in the last 2 hide_s (the same robot
//     re-found under a new id), and matches that jump further than a robot's radius.
// Units: seconds, metres, table coordinates.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace gs::hardware::vision {

struct TrackerOptions {
  double robot_radius_m = 0.0165;
  double max_speed_mps = 0.03;    ///< cap on the predicted speed (kilobots: about 0.01)
  double gate_m = 0.012;          ///< match radius around a prediction, plus max_speed x the gap
  double max_gate_m = 0.03;       ///< the gate never grows beyond this
  double hide_s = 1.0;            ///< a robot unseen for less keeps its id
  int confirm_hits = 2;           ///< detections before a new track gets an id
  double confirm_window_s = 0.5;  ///< ... within this time, else it is dropped
};

struct TrackedRobot {
  int id = 0;
  cv::Point2d p_m;  ///< the detection's position (measured, not filtered)
};

struct TrackerSummary {
  long tracks_started = 0;  ///< ids given
  long tracks_lost = 0;     ///< tracks ended after hide_s unseen
  long gaps_bridged = 0;    ///< a robot seen again after one or more missed frames, same id
  long tentative_dropped = 0;
  long estimated_switches = 0;
  long reacquired = 0;  ///< of which: new ids born where a track was just lost
  long long_jumps = 0;  ///< of which: matches over a robot's radius
};

class RobotTracker {
 public:
  explicit RobotTracker(const TrackerOptions& options = {});

  /// Predicted positions at t_s of the tracks not yet lost (confirmed ones first).
  std::vector<cv::Point2d> predict(double t_s) const;
  /// Feeds one frame's detections (times must increase). `out`: the robots with an id that
  /// were detected in this frame.
  void update(double t_s, const std::vector<cv::Point2d>& detections, std::vector<TrackedRobot>& out);
  const TrackerSummary& summary() const { return summary_; }
  /// Tracks alive now (confirmed, including coasting ones).
  int live_tracks() const;

 private:
  struct Track {
    int id = -1;  // -1 while tentative
    cv::Point2d p, v;
    double t_last = 0, t_first = 0;
    int hits = 0;
    bool missed_last = false;
  };
  struct Lost {
    cv::Point2d p;
    double t;
  };
  TrackerOptions opt_;
  std::vector<Track> tracks_;
  std::vector<Lost> recently_lost_;
  int next_id_ = 0;
  bool have_t_ = false;
  double last_t_ = 0;
  TrackerSummary summary_;
};

}  // namespace gs::hardware::vision
