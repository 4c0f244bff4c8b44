// SPDX-License-Identifier: MIT
// Internal to fit/: the replays of all pushing windows, memoized by the exact friction value.
//
// Why it exists: each friction tried costs a replay of every pushing window, and the bracket
// search, Ceres (value and central differences), the covariance, the sandwich and profile sds and
// the report all ask for replays at the same few frictions. With the cache each (window, mu) is
// simulated once. A request for frictions not yet seen replays every window at each of them on
// `jobs` threads; the results are stored per (mu, window) and summed in window order, so nothing
// depends on the thread count.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "core/geometry.h"
#include "fit/push_windows.h"

namespace gs::fit::detail {

/// One window's replay at one friction: its residuals (3 per recorded sample, see
/// WindowReplay::run) and the simulated object poses at the recorded times.
struct ReplayResult {
  std::vector<double> r;
  std::vector<Pose> sim;
};

class ReplayCache {
 public:
  /// `rp` and `wins` must outlive the cache. step_rel: the relative central-difference step.
  ReplayCache(const WindowReplay& rp, const std::vector<PushWindow>& wins, int jobs, double step_rel)
      : rp_(rp), wins_(wins), jobs_(jobs), step_rel_(step_rel) {}

  /// Replays every window at each friction of `mus` not replayed yet, in parallel.
  void prepare(const std::vector<double>& mus);
  /// Window w's replay at mu (replayed first if needed).
  const ReplayResult& at(std::size_t w, double mu);
  /// Sum of squared residuals over all windows (plain, not robust), in window order, m^2.
  double cost(double mu);
  /// Window w's sum of squared residuals at mu, m^2.
  double window_cost(std::size_t w, double mu);
  /// The central-difference step at mu (as Ceres' numeric differentiation chooses it).
  double step(double mu) const;
  /// Window replays simulated so far (each (window, mu) once).
  long replays() const { return replays_; }
  std::size_t windows() const { return wins_.size(); }

 private:
  const WindowReplay& rp_;
  const std::vector<PushWindow>& wins_;
  int jobs_;
  double step_rel_;
  std::map<double, std::vector<ReplayResult>> cache_;
  long replays_ = 0;
};

}  // namespace gs::fit::detail
