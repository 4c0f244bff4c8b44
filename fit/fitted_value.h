// SPDX-License-Identifier: MIT
// Internal to fit/: whether a fitted parameter is identified, and the calibration entry that says so.
#pragma once

#include <string>
#include <vector>

#include "core/calibration.h"

namespace gs::fit::detail {

/// Writes `value` and `sd` into v with status "fitted", or leaves v without a value and with
/// status "not identifiable: <why>" (and a message in msgs) when the residuals do not depend on it
/// (jtj <= 1e-12 jtj_max), the covariance is rank deficient (!cov_ok), the fit ran to a bound
/// (lo, hi), or sd exceeds max_rel_sd times the value. A parameter is never left silently at its
/// start value.
void set_status(CalibratedValue& v, double value, double sd, bool cov_ok, double jtj, double jtj_max, double lo,
                double hi, double max_rel_sd, const char* name, std::vector<std::string>& msgs);

}  // namespace gs::fit::detail
