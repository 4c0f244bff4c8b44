// SPDX-License-Identifier: MIT
// The statistics of the claims table: 95 % intervals over seeds and the rules that turn them into
// verdicts.
//
// Why it exists: every claim is measured over many seeds with noise, so a verdict must say how
// sure it is. One small set of methods, stated once on the report's page before the numbers:
//   - a mean over seeds: Student's t interval, mean ± t(n-1) · sd / sqrt(n);
//   - a difference of two means (independent runs): Welch's interval, with the
//     Welch-Satterthwaite degrees of freedom;
//   - a fraction of runs (e.g. the goal reached): Wilson's score interval;
//   - the optimum of a sweep (the argmax over C of the mean): a percentile bootstrap that
//     resamples each point's seeds with replacement, from a fixed seed, so that a report's
//     numbers are reproducible.
// The verdicts have three values: "agree" when the interval lies on the paper's side of its
// threshold, "disagree" when it lies on the other side, "inconclusive" when it holds the
// threshold (more seeds may decide it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gs::reports::stats {

/// An estimate with its two-sided interval at `level`.
struct Interval {
  double value = 0;  ///< the mean, the difference of means, or the fraction
  double lo = 0, hi = 0;
  std::size_t n = 0;  ///< samples (for a difference: of the first group)
  double sd = 0;      ///< sample standard deviation (means only; 0 otherwise)
};

/// The quantile of Student's t distribution with `df` (> 0, need not be whole) degrees of freedom.
double student_t_quantile(double p, double df);

/// Student's t interval of the mean of `x` (n >= 2; for n = 1 the interval is the value itself,
/// for n = 0 all NaN).
Interval mean_t(const std::vector<double>& x, double level = 0.95);

/// Welch's interval of mean(a) - mean(b) (each n >= 2; else the interval is NaN). When both
/// groups have zero variance the interval is the difference itself.
Interval welch_difference(const std::vector<double>& a, const std::vector<double>& b, double level = 0.95);

/// Wilson's score interval of the fraction k / n (n >= 1).
Interval wilson(std::size_t k, std::size_t n, double level = 0.95);

/// "agree" / "disagree" / "inconclusive" for a claim "value > threshold" judged by its interval:
/// agree when lo > threshold, disagree when hi < threshold.
std::string verdict_above(const Interval& i, double threshold);
/// The same for "value < threshold": agree when hi < threshold, disagree when lo > threshold.
std::string verdict_below(const Interval& i, double threshold);

/// The optimum of a sweep: which point has the largest mean, and how sure that is.
struct ArgmaxBootstrap {
  std::size_t best = 0;       ///< index of the largest mean of the samples themselves
  double lo = 0, hi = 0;      ///< percentile interval of the optimum's x over the resamples
  std::vector<double> share;  ///< per point: the fraction of resamples in which it is the optimum
  std::size_t resamples = 0;
};

/// Resamples each point's samples (groups[i], at x[i]) with replacement `resamples` times, from
/// `seed` (a SplitMix64 stream, the same on every platform), and takes the argmax of the
/// resampled means each time. Ties go to the smaller index. Throws gs::Error when sizes differ or
/// a group is empty.
ArgmaxBootstrap bootstrap_argmax(const std::vector<double>& x, const std::vector<std::vector<double>>& groups,
                                 std::size_t resamples, std::uint64_t seed, double level = 0.95);

/// {"mean" (or "value"), "lo", "hi", "n", "sd", "samples"?}: `key` names the estimate; a NaN is
/// written as null.
nlohmann::json to_json(const Interval& i, const char* key = "mean");
nlohmann::json to_json(const Interval& i, const std::vector<double>& samples);

/// "MEAN [LO, HI]" with `digits` decimals.
std::string fmt_interval(const Interval& i, int digits);

}  // namespace gs::reports::stats
