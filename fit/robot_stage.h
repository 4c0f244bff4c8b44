// SPDX-License-Identifier: MIT
// Internal to fit/: stage 1, the robots' speed and response time from free-motion segments
// (fit/README.md, "The fit", 1).
#pragma once

#include <map>

#include "fit/fit.h"
#include "fit/tracks.h"

namespace gs::fit::detail {

/// Selects the free-motion segments of `rec` and fits speed_mps and response_time_s with Ceres
/// (autodiff, multi-start over tau, then Huber), writing res.calibration's robot values, samples,
/// segments and residual RMS, res.residuals_m and res.segments. Throws gs::Error when there are
/// too few free-motion samples to identify them.
void fit_robots(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks, const FitOptions& opt,
                FitResult& res);

}  // namespace gs::fit::detail
