// SPDX-License-Identifier: MIT
// The claims table of the report: each claim of the paper beside what our runs measured.
//
// Why it exists: every cell of the table is computed from the runs, never written by hand. The
// report writes its claim runs to RUNS_DIR/<name>/ (trajectory.csv, summary.json, ...), and
// compute_claims() reads them back from disk, so the table can be recomputed from a report's
// folder alone (the test does that, and changes a run to see a verdict change). claim_runs()
// says which runs the claims need; the report runs them.
//
// Also compares the runs with the authors' original simulations, re-run with the page clock at
// exactly 1/60 s per step (so in simulated time) and repeated with the pushing point shifted by
// up to 8e-12 m to show the band of equally valid outcomes: the door angle at 5 s and 10 s for
// each C against that band [min, max], the translation's object x at 20 s against the spread of
// the five original start angles, the orientation's time to its first target against the
// originals' start positions, and the line-following object x at 20, 40 and 60 s against the
// original's console log and its re-run. The claims' statements and every number they and the
// comparison use are in reports/reference_values.toml, each with its source
// (reports/reference_values.h).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario.h"

namespace gs::reports {

struct ClaimOptions {
  bool quick = false;  ///< fewer seeds and shorter runs (the verdicts may then differ)
  /// Noisy runs per claim (per pushing point, controller, ...); 0: the reference values'
  /// statistics.seeds, or statistics.quick_seeds with quick. At least 2 (an interval needs two).
  int seeds = 0;
};

/// The seed count `o` gives (its seeds, or the default of its mode). Throws gs::Error below 2.
int claim_seed_count(const ClaimOptions& o);

/// One run the claims need: written to RUNS_DIR/name/.
struct ClaimRun {
  std::string name;                    ///< folder name, e.g. "door_noise_c0.625_s1"
  Scenario scenario;                   ///< resolved (overrides, duration and seed applied)
  std::string summary;                 ///< for the report: "door, C = 0.625 L, Brownian 20 N, seed 1"
  std::vector<std::string> overrides;  ///< what was applied to the preset
  bool video = false;                  ///< the report renders this run's video (one per task)
};

/// The runs the claims (and the report's contact sheets and videos) need. Throws gs::Error if
/// a preset is missing.
std::vector<ClaimRun> claim_runs(const ClaimOptions& options);

/// The claims and the reference comparisons, computed from the run folders under runs_dir
/// (trajectory.csv and summary.json of each ClaimRun). Throws gs::Error naming the file when a
/// run is missing or malformed. Layout:
///   {"quick": bool, "seeds": N, "statistics": {"level", "method", ...},
///    "claims": [{"id", "section", "claim", "rule", "measured", "values": {...}, "seeds": [...],
///                "runs": [...], "verdict": "agree" | "disagree" | "inconclusive"}],
///    "door": {"points": [{"c", "label", "rate_deg_per_s": interval, "engaged": interval}],
///             "sweep": {"c": [...], "mean", "lo", "hi": [...], "optimum_c", "optimum_lo",
///                       "optimum_hi", "optimum_share": [...], ...}},
///    "reference": [{"id", "quantity", "original", "original_min", "original_max", "band",
///                   "source", "measured", "run", "verdict": "within" | "outside"}]}
nlohmann::json compute_claims(const std::string& runs_dir, const ClaimOptions& options);

}  // namespace gs::reports
