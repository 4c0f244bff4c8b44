// SPDX-License-Identifier: MIT
#include "reports/claim_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace gs::reports::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean_of(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

/// Sample variance (n - 1 in the denominator); 0 for fewer than two samples.
double variance_of(const std::vector<double>& x, double mean) {
  if (x.size() < 2) return 0;
  double s = 0;
  for (double v : x) s += (v - mean) * (v - mean);
  return s / static_cast<double>(x.size() - 1);
}

double normal_quantile(double p) { return boost::math::quantile(boost::math::normal_distribution<double>(), p); }

/// SplitMix64 (Steele, Lea and Flood 2014): a small generator whose stream is fixed by its seed
/// on every platform, unlike the standard library's distributions.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, n), without modulo bias (rejection of the top partial range).
  std::size_t below(std::size_t n) {
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t r;
    do r = next();
    while (r >= limit);
    return static_cast<std::size_t>(r % n);
  }
};

}  // namespace

double student_t_quantile(double p, double df) {
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

Interval mean_t(const std::vector<double>& x, double level) {
  Interval r;
  r.n = x.size();
  if (x.empty()) return {kNaN, kNaN, kNaN, 0, kNaN};
  r.value = mean_of(x);
  r.sd = std::sqrt(variance_of(x, r.value));
  if (x.size() < 2) {
    r.lo = r.hi = r.value;
    return r;
  }
  const double half =
      student_t_quantile(0.5 + level / 2, double(x.size() - 1)) * r.sd / std::sqrt(static_cast<double>(x.size()));
  r.lo = r.value - half;
  r.hi = r.value + half;
  return r;
}

Interval welch_difference(const std::vector<double>& a, const std::vector<double>& b, double level) {
  Interval r;
  r.n = a.size();
  if (a.size() < 2 || b.size() < 2) return {kNaN, kNaN, kNaN, a.size(), 0};
  const double ma = mean_of(a), mb = mean_of(b);
  const double va = variance_of(a, ma) / double(a.size()), vb = variance_of(b, mb) / double(b.size());
  r.value = ma - mb;
  const double se2 = va + vb;
  if (se2 == 0) {
    r.lo = r.hi = r.value;
    return r;
  }
  // Welch-Satterthwaite: df = (va + vb)^2 / (va^2 / (na - 1) + vb^2 / (nb - 1)).
  const double df = se2 * se2 / (va * va / double(a.size() - 1) + vb * vb / double(b.size() - 1));
  const double half = student_t_quantile(0.5 + level / 2, df) * std::sqrt(se2);
  r.lo = r.value - half;
  r.hi = r.value + half;
  return r;
}

Interval wilson(std::size_t k, std::size_t n, double level) {
  if (n == 0) return {kNaN, kNaN, kNaN, 0, 0};
  const double z = normal_quantile(0.5 + level / 2), nn = double(n), p = double(k) / nn;
  const double denom = 1 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half), n, 0};
}

std::string verdict_above(const Interval& i, double threshold) {
  if (i.lo > threshold) return "agree";
  if (i.hi < threshold) return "disagree";
  return "inconclusive";
}

std::string verdict_below(const Interval& i, double threshold) {
  if (i.hi < threshold) return "agree";
  if (i.lo > threshold) return "disagree";
  return "inconclusive";
}

ArgmaxBootstrap bootstrap_argmax(const std::vector<double>& x, const std::vector<std::vector<double>>& groups,
                                 std::size_t resamples, std::uint64_t seed, double level) {
  if (x.size() != groups.size() || x.empty())
    throw Error(fmt::format("bootstrap_argmax: {} points but {} groups of samples", x.size(), groups.size()));
  for (const auto& g : groups)
    if (g.empty()) throw Error("bootstrap_argmax: a point has no samples");
  if (resamples == 0) throw Error("bootstrap_argmax: needs at least one resample");
  auto argmax = [](const std::vector<double>& means) {
    return static_cast<std::size_t>(std::max_element(means.begin(), means.end()) - means.begin());
  };
  ArgmaxBootstrap r;
  r.resamples = resamples;
  std::vector<double> means(groups.size());
  for (std::size_t i = 0; i < groups.size(); ++i) means[i] = mean_of(groups[i]);
  r.best = argmax(means);
  SplitMix64 rng{seed};
  std::vector<double> best_x(resamples);
  std::vector<std::size_t> count(groups.size(), 0);
  for (std::size_t b = 0; b < resamples; ++b) {
    for (std::size_t i = 0; i < groups.size(); ++i) {
      double s = 0;
      for (std::size_t k = 0; k < groups[i].size(); ++k) s += groups[i][rng.below(groups[i].size())];
      means[i] = s / double(groups[i].size());
    }
    const std::size_t m = argmax(means);
    ++count[m];
    best_x[b] = x[m];
  }
  std::sort(best_x.begin(), best_x.end());
  // Percentiles by rank: the floor(a B)-th and the ceil((1 - a) B)-th smallest, a = (1 - level) / 2.
  const double a = (1 - level) / 2, B = double(resamples);
  const auto lo_rank = static_cast<std::size_t>(std::floor(a * B));
  const auto hi_rank = static_cast<std::size_t>(std::max(1.0, std::ceil((1 - a) * B)));
  r.lo = best_x[std::min(lo_rank, resamples - 1)];
  r.hi = best_x[std::min(hi_rank, resamples) - 1];
  for (std::size_t c : count) r.share.push_back(double(c) / B);
  return r;
}

nlohmann::json to_json(const Interval& i, const char* key) {
  // Not a number (too few samples) is written as null, as it reads back.
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{key, num(i.value)}, {"lo", num(i.lo)}, {"hi", num(i.hi)}, {"n", i.n}, {"sd", num(i.sd)}};
}

nlohmann::json to_json(const Interval& i, const std::vector<double>& samples) {
  nlohmann::json j = to_json(i);
  j["samples"] = samples;
  return j;
}

std::string fmt_interval(const Interval& i, int digits) {
  return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", i.value, digits, i.lo, digits, i.hi, digits);
}

}  // namespace gs::reports::stats
