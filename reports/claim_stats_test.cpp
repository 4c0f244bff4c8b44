// SPDX-License-Identifier: MIT
// The claims' statistics against values worked out by hand (the arithmetic is in the comments).
#include "reports/claim_stats.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace st = gs::reports::stats;

TEST(ClaimStats, StudentTQuantilesMatchTheTables) {
  // Printed t tables, two-sided 95 %: df 1: 12.706, df 4: 2.776, df 29: 2.045; df -> inf: 1.960.
  EXPECT_NEAR(st::student_t_quantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(st::student_t_quantile(0.975, 4), 2.7764, 1e-4);
  EXPECT_NEAR(st::student_t_quantile(0.975, 29), 2.0452, 1e-4);
  EXPECT_NEAR(st::student_t_quantile(0.975, 1e9), 1.9600, 1e-4);
}

TEST(ClaimStats, MeanIntervalOfOneToFive) {
  // {1, 2, 3, 4, 5}: mean 3, sd = sqrt(10 / 4) = 1.5811, se = sd / sqrt(5) = 0.70711;
  // half width = 2.77645 * 0.70711 = 1.96324: [1.03676, 4.96324].
  const st::Interval i = st::mean_t({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(i.value, 3.0);
  EXPECT_NEAR(i.sd, 1.58114, 1e-5);
  EXPECT_NEAR(i.lo, 1.03676, 1e-5);
  EXPECT_NEAR(i.hi, 4.96324, 1e-5);
  EXPECT_EQ(i.n, 5u);
  // 90 %: t(0.95, 4) = 2.13185, half = 1.50744.
  const st::Interval j = st::mean_t({1, 2, 3, 4, 5}, 0.90);
  EXPECT_NEAR(j.hi - j.value, 1.50744, 1e-5);
}

TEST(ClaimStats, MeanIntervalEdgeCases) {
  const st::Interval one = st::mean_t({7.5});
  EXPECT_EQ(one.value, 7.5);
  EXPECT_EQ(one.lo, 7.5);
  EXPECT_EQ(one.hi, 7.5);
  const st::Interval same = st::mean_t({2, 2, 2, 2});
  EXPECT_EQ(same.lo, 2.0);
  EXPECT_EQ(same.hi, 2.0);
  EXPECT_TRUE(std::isnan(st::mean_t({}).value));
}

TEST(ClaimStats, WelchIntervalOfTwoGroupsOfThree) {
  // a = {1, 2, 3}, b = {4, 5, 6}: both variances 1, so va = vb = 1/3, se = sqrt(2/3) = 0.81650;
  // df = (2/3)^2 / ((1/3)^2 / 2 + (1/3)^2 / 2) = 4; half = 2.77645 * 0.81650 = 2.26696.
  const st::Interval d = st::welch_difference({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(d.value, -3.0);
  EXPECT_NEAR(d.lo, -5.26696, 1e-5);
  EXPECT_NEAR(d.hi, -0.73304, 1e-5);
  // Unequal variances: a = {0, 2} (var 2), b = {0, 0, 0, 0} (var 0): se = sqrt(2/2) = 1, df =
  // 1 / (1 / 1) = 1, half = 12.7062: [1 - 12.7062, 1 + 12.7062].
  const st::Interval u = st::welch_difference({0, 2}, {0, 0, 0, 0});
  EXPECT_NEAR(u.lo, 1 - 12.7062, 1e-4);
  EXPECT_NEAR(u.hi, 1 + 12.7062, 1e-4);
  EXPECT_TRUE(std::isnan(st::welch_difference({1}, {1, 2}).lo));
}

TEST(ClaimStats, WilsonIntervals) {
  // 0 of 10: centre = (z^2 / 20) / (1 + z^2 / 10) = half width, so [0, z^2 / (10 + z^2)] =
  // [0, 3.84146 / 13.84146] = [0, 0.27753].
  const st::Interval zero = st::wilson(0, 10);
  EXPECT_EQ(zero.value, 0.0);
  EXPECT_NEAR(zero.lo, 0.0, 1e-12);
  EXPECT_NEAR(zero.hi, 0.27753, 1e-5);
  // 15 of 30: symmetric about 0.5, half = (z / (1 + z^2 / 30)) sqrt(0.25 / 30 + z^2 / 3600)
  // = 1.66830 * 0.10199 = 0.16846 (0.16846 = 0.5 - 0.33154).
  const st::Interval half = st::wilson(15, 30);
  EXPECT_NEAR(half.lo, 0.33154, 1e-5);
  EXPECT_NEAR(half.hi, 0.66846, 1e-5);
  // 29 of 30: centre (0.96667 + 0.06402) / 1.12805 = 0.91369, half 0.08039: [0.83330, 0.99409].
  const st::Interval most = st::wilson(29, 30);
  EXPECT_NEAR(most.lo, 0.83330, 1e-5);
  EXPECT_NEAR(most.hi, 0.99409, 1e-5);
}

TEST(ClaimStats, VerdictRules) {
  EXPECT_EQ(st::verdict_above({1.5, 1, 2}, 0), "agree");
  EXPECT_EQ(st::verdict_above({-1.5, -2, -1}, 0), "disagree");
  EXPECT_EQ(st::verdict_above({0.2, -1, 1}, 0), "inconclusive");
  EXPECT_EQ(st::verdict_above({0.9, 0.834, 0.994}, 0.75), "agree");  // 29 of 30 reached
  EXPECT_EQ(st::verdict_above({0.5, 0.332, 0.668}, 0.75), "disagree");
  EXPECT_EQ(st::verdict_below({2.0, 1.0, 3.0}, 4.0), "agree");
  EXPECT_EQ(st::verdict_below({6.0, 5.0, 7.0}, 4.0), "disagree");
  EXPECT_EQ(st::verdict_below({4.0, 3.0, 5.0}, 4.0), "inconclusive");
  // A NaN interval (too few samples) decides nothing.
  EXPECT_EQ(st::verdict_above({NAN, NAN, NAN}, 0), "inconclusive");
}

TEST(ClaimStats, BootstrapOfASweepThatCannotChange) {
  // Every resample of {1, 1, 1} has mean 1 and of {2, 2, 2} mean 2: the optimum is x = 0.7 always.
  const st::ArgmaxBootstrap b = st::bootstrap_argmax({0.5, 0.7}, {{1, 1, 1}, {2, 2, 2}}, 500, 1);
  EXPECT_EQ(b.best, 1u);
  EXPECT_EQ(b.lo, 0.7);
  EXPECT_EQ(b.hi, 0.7);
  EXPECT_EQ(b.share, (std::vector<double>{0.0, 1.0}));
}

TEST(ClaimStats, BootstrapOfACoinAgainstAConstant) {
  // Point 0 has samples {0, 1}: a resample's mean is 0, 0.5 or 1 with probability 1/4, 1/2, 1/4.
  // Point 1 is always 0.5. Ties go to the smaller index, so point 0 is the optimum with
  // probability 3/4 (mean 0.5 or 1), point 1 with 1/4: both x are inside the 95 % interval.
  const st::ArgmaxBootstrap b = st::bootstrap_argmax({0.0, 1.0}, {{0, 1}, {0.5, 0.5}}, 4000, 2016);
  EXPECT_EQ(b.best, 0u);  // the sample means tie at 0.5
  EXPECT_NEAR(b.share[0], 0.75, 0.03);
  EXPECT_NEAR(b.share[1], 0.25, 0.03);
  EXPECT_EQ(b.lo, 0.0);
  EXPECT_EQ(b.hi, 1.0);
  // The same seed gives the same resamples; another seed other ones.
  const st::ArgmaxBootstrap again = st::bootstrap_argmax({0.0, 1.0}, {{0, 1}, {0.5, 0.5}}, 4000, 2016);
  EXPECT_EQ(again.share, b.share);
  const st::ArgmaxBootstrap other = st::bootstrap_argmax({0.0, 1.0}, {{0, 1}, {0.5, 0.5}}, 4000, 7);
  EXPECT_NE(other.share, b.share);
}

TEST(ClaimStats, BootstrapRejectsMismatchedInput) {
  EXPECT_THROW(st::bootstrap_argmax({0.0, 1.0}, {{1.0}}, 10, 1), gs::Error);
  EXPECT_THROW(st::bootstrap_argmax({0.0}, {{}}, 10, 1), gs::Error);
}
