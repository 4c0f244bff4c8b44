// SPDX-License-Identifier: MIT
// The reference numbers of the report: the claims of the paper and the results of the original
// simulations that the runs are tested against (reports/reference_values.toml).
//
// Why it exists: the claims table and the comparison table put each figure of the paper or of the
// original simulations beside what our runs measured. Those figures are data, not code: one file
// holds them, each with its source in words (the paper's section, or the original simulations'
// re-run), so that a reader can check a number where it is stated and a change to one is a change
// to the file. The file is embedded into the binary (the report runs from any directory) and
// parsed once; parse_reference_values() checks every key, so that a bad edit is an error naming
// the file, line and key before any simulation starts.
#pragma once

#include <string>
#include <vector>

namespace gs::reports {

/// A point the swarm pushes a door at: C as a fraction of the door length L, from the pivot.
struct PushingPoint {
  double c = 0;       ///< in (0, 1]
  std::string label;  ///< the paper's name, e.g. "5L/8"
};

/// A claim of the paper, as the claims table states it.
struct ClaimText {
  std::string section;  ///< where the paper makes it, e.g. "§IV.a, Fig. 2"
  std::string claim;    ///< the statement
};

/// One group of rows of the comparison table with the original simulations.
struct OriginalSource {
  std::string source;  ///< e.g. "the original simulations (Fig. 2's page) re-run in simulated time"
  std::string band;    ///< what the band [min, max] is
};

/// The door angle θ (the paper's tilt from vertical) of the original at one time and pushing point.
struct DoorAngleBand {
  double c = 0;    ///< one of ReferenceValues::door.pushing_points
  double t_s = 0;  ///< simulated time
  double median_deg = 0, min_deg = 0, max_deg = 0;
};

/// The translation's object x in the original, for one start angle.
struct TranslationX {
  int tilt_deg = 0;  ///< one of ReferenceValues::translation.start_tilts_deg
  double x_m = 0;
};

/// The line-following object x at one time: the original page re-run, and its console log.
struct LineX {
  double t_s = 0, rerun_x_m = 0, log_x_m = 0;
};

struct ReferenceValues {
  // ---- how the claims are measured and judged ----
  struct Statistics {
    int seeds = 30;       ///< noisy runs per claim (per pushing point, per controller), `report --seeds`
    int quick_seeds = 5;  ///< the same with --quick
    double level = 0.95;  ///< of every interval
    long bootstrap_resamples = 2000;
    unsigned long long bootstrap_seed = 1;
    double min_reached_fraction = 0.75;  ///< a "reached" claim agrees when its interval lies above
  } statistics;

  // ---- the claim runs ----
  struct Door {
    std::vector<PushingPoint> pushing_points;    ///< the paper's four, Fig. 2, and the original's 7L/12
    std::vector<double> sweep_c, quick_sweep_c;  ///< the C sweep of the band (full, --quick)
    double brownian_force_N = 0;                 ///< noise of the runs the door claims are measured on
    double rate_from_s = 0, rate_to_s = 0;       ///< the turning rate's window
  } door;
  struct Translation {
    std::vector<int> start_tilts_deg;  ///< Fig. 4's start angles
    double duration_s = 0;             ///< of each run
  } translation;
  /// The noisy runs of the free-object tasks (translation, line, pose, Alg. 1).
  struct Tasks {
    double brownian_force_N = 0;
    double line_s = 0, quick_line_s = 0;              ///< line-following run length
    double pose_s = 0, quick_pose_s = 0;              ///< pose control (Alg. 2) run length
    double pose_naive_s = 0, quick_pose_naive_s = 0;  ///< Alg. 1 run length
  } tasks;
  struct RigDoor {
    std::vector<PushingPoint> pushing_points;  ///< the trials of §V
    double duration_s = 0;                     ///< length of each trial
    double quick_duration_s = 0;               ///< the same with --quick
  } rig_door;

  // ---- the claims ----
  struct FastestTurning {
    ClaimText text;
    double fastest_c = 0;         ///< a door pushing point
    std::vector<double> among_c;  ///< the door pushing points it is compared with (fastest_c among them)
  } fastest_turning, original_fastest;
  struct EndLosesRobots {
    ClaimText text;
    double end_c = 0, compare_c = 0;  ///< fewer robots push at end_c than at compare_c
  } end_loses_robots;
  struct DthetaConverges {
    ClaimText text;
    double final_abs_dtheta_deg = 0;  ///< tolerance on every run's final |Δθ|
  } dtheta_converges;
  ClaimText line_reached, pose_reached, perpendicular_splits_less;
  struct RigHalfTurnsDoor {
    ClaimText text;
    double further_c = 0, than_c = 0;  ///< rig pushing points
  } rig_half_turns_door;

  // ---- the original simulations ----
  struct DoorAngle {
    OriginalSource source;
    std::vector<DoorAngleBand> values;
  } door_angle;
  struct TranslationXs {
    OriginalSource source;
    double t_s = 0;               ///< when x is compared
    double min_m = 0, max_m = 0;  ///< the band, common to every start angle
    std::vector<TranslationX> values;
  } translation_x;
  struct OrientationFirstTarget {
    OriginalSource source;
    double within_deg = 0;  ///< θ this close to the target counts as reached
    double steps_per_s = 0;
    long original_step = 0, min_step = 0, max_step = 0;
  } orientation_first_target;
  struct LineXs {
    OriginalSource source;
    std::vector<LineX> values;
  } line_x;
};

/// Parses and checks a reference-values file. Throws gs::Error "SOURCE:LINE: field 'KEY': why"
/// for a TOML syntax error, an unknown or missing key, a wrong type, a value out of range, a band
/// whose min exceeds its max or does not hold its value, and a pushing point or start angle that
/// the claim runs do not cover.
ReferenceValues parse_reference_values(const std::string& toml_text, const std::string& source);

/// The embedded reports/reference_values.toml, parsed on first use (thread-safe). Throws gs::Error
/// as parse_reference_values() does, on every call, when the embedded file is bad.
const ReferenceValues& reference_values();

/// The text of the embedded reports/reference_values.toml.
const char* reference_values_toml();

/// A door's pushing point with this c, or nullptr.
const PushingPoint* find_pushing_point(const std::vector<PushingPoint>& points, double c);

}  // namespace gs::reports
