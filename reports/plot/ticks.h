// SPDX-License-Identifier: MIT
// "Nice" axis ticks: steps of 1, 2 or 5 times a power of ten.
//
// Why it exists: axis limits taken from data (0 .. 71.93°) must become readable ticks
// (0, 20, 40, 60, 80) and limits that end on a tick; fixed limits keep their ends and get the
// ticks that fall inside them.
#pragma once

#include <string>
#include <vector>

namespace gs::plot {

struct Ticks {
  double step = 0;             ///< 1, 2 or 5 × 10^k
  int decimals = 0;            ///< digits after the point needed to print the step exactly
  std::vector<double> values;  ///< the multiples of step inside [lo, hi], ascending
};

/// The smallest step of the form {1, 2, 5} × 10^k that is >= raw (raw > 0, finite).
double nice_step(double raw);

/// Ticks inside [lo, hi] (lo < hi, both finite) with at most max_ticks values (max_ticks >= 2).
/// Examples: [0, 30] -> step 5, 0 5 ... 30; [-0.3, 1.7] -> step 0.5, 0 0.5 1 1.5.
/// Throws gs::Error on a non-finite or empty range.
Ticks nice_ticks(double lo, double hi, int max_ticks = 7);

struct Limits {
  double lo = 0, hi = 1;
};

/// Axis limits for data spanning [lo, hi]: widened outward to multiples of the nice step for
/// max_ticks ticks. A zero-width range (a constant series) is widened by 10 % of |lo| (or by 1
/// around 0) first. Example: [0, 71.93] -> [0, 80].
Limits auto_limits(double lo, double hi, int max_ticks = 7);

/// A tick label: `decimals` digits after the point, U+2212 MINUS SIGN for negatives, never "-0".
std::string tick_label(double value, int decimals);

}  // namespace gs::plot
