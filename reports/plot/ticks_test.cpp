// SPDX-License-Identifier: MIT
#include "reports/plot/ticks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace gs::plot {
namespace {

std::vector<double> seq(double a, double step, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + step * i);
  return v;
}

void expect_values(const Ticks& t, const std::vector<double>& want) {
  ASSERT_EQ(t.values.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(t.values[i], want[i], 1e-12) << "tick " << i;
}

TEST(NiceStep, RoundsUpToOneTwoFive) {
  EXPECT_DOUBLE_EQ(nice_step(5.0), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(4.3), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(5.01), 10.0);
  EXPECT_DOUBLE_EQ(nice_step(0.333), 0.5);
  EXPECT_DOUBLE_EQ(nice_step(0.15), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_step(1.2e-3), 2e-3);
  EXPECT_DOUBLE_EQ(nice_step(999.0), 1000.0);
  EXPECT_THROW(nice_step(0.0), Error);
  EXPECT_THROW(nice_step(-1.0), Error);
}

TEST(NiceTicks, ZeroToThirtyStepsByFive) {
  Ticks t = nice_ticks(0, 30);
  EXPECT_DOUBLE_EQ(t.step, 5);
  EXPECT_EQ(t.decimals, 0);
  expect_values(t, seq(0, 5, 7));
}

TEST(NiceTicks, FractionalRangeStepsByHalf) {
  Ticks t = nice_ticks(-0.3, 1.7);
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  EXPECT_EQ(t.decimals, 1);
  expect_values(t, {0, 0.5, 1.0, 1.5});
  // No negative zero among the ticks.
  EXPECT_FALSE(std::signbit(t.values[0]));
}

TEST(NiceTicks, PaperAxes) {
  expect_values(nice_ticks(-30, 30), seq(-30, 10, 7));  // Fig. 4 Δθ
  expect_values(nice_ticks(0, 200), seq(0, 50, 5));     // Figs. 3 and 5 time
  expect_values(nice_ticks(10, 28), {10, 15, 20, 25});  // Fig. 4 x-position
  Ticks small = nice_ticks(0.1, 0.3, 5);                // exact decimal multiples
  EXPECT_DOUBLE_EQ(small.step, 0.05);
  EXPECT_EQ(small.decimals, 2);
  EXPECT_EQ(small.values[4], 0.3);
}

TEST(NiceTicks, NeverMoreThanAskedFor) {
  for (int max_ticks = 2; max_ticks <= 11; ++max_ticks)
    for (double hi : {0.7, 3.0, 17.0, 99.9, 255.0, 1234.5}) {
      Ticks t = nice_ticks(-hi / 3, hi, max_ticks);
      EXPECT_LE(static_cast<int>(t.values.size()), max_ticks) << hi << " " << max_ticks;
      EXPECT_GE(t.values.size(), 1u);
      for (double v : t.values) {
        EXPECT_GE(v, -hi / 3 - 1e-9);
        EXPECT_LE(v, hi + 1e-9);
      }
    }
}

TEST(NiceTicks, RejectsBadRanges) {
  EXPECT_THROW(nice_ticks(1, 1), Error);
  EXPECT_THROW(nice_ticks(2, 1), Error);
  EXPECT_THROW(nice_ticks(0, std::nan("")), Error);
  EXPECT_THROW(nice_ticks(-INFINITY, 1), Error);
}

TEST(AutoLimits, WidenToTicks) {
  Limits l = auto_limits(0, 71.93);
  EXPECT_DOUBLE_EQ(l.lo, 0);
  EXPECT_DOUBLE_EQ(l.hi, 80);
  l = auto_limits(-0.3, 1.7);
  EXPECT_DOUBLE_EQ(l.lo, -0.5);
  EXPECT_DOUBLE_EQ(l.hi, 2.0);
  l = auto_limits(-2.5e-6, 59.1);  // a hair below a tick ends on it (step 10)
  EXPECT_DOUBLE_EQ(l.lo, 0);
  EXPECT_DOUBLE_EQ(l.hi, 60);
  l = auto_limits(-0.2, 59.1);  // clearly below: one step more
  EXPECT_DOUBLE_EQ(l.lo, -10);
  l = auto_limits(10, 30);  // already on ticks: unchanged
  EXPECT_DOUBLE_EQ(l.lo, 10);
  EXPECT_DOUBLE_EQ(l.hi, 30);
}

TEST(AutoLimits, ConstantSeriesGetsARange) {
  Limits l = auto_limits(30, 30);
  EXPECT_LT(l.lo, 30);
  EXPECT_GT(l.hi, 30);
  l = auto_limits(0, 0);
  EXPECT_LE(l.lo, -1);
  EXPECT_GE(l.hi, 1);
  EXPECT_THROW(auto_limits(2, 1), Error);
}

TEST(TickLabel, DecimalsAndMinusSign) {
  EXPECT_EQ(tick_label(5, 0), "5");
  EXPECT_EQ(tick_label(0.5, 1), "0.5");
  EXPECT_EQ(tick_label(1, 1), "1.0");
  EXPECT_EQ(tick_label(-15, 0), "\u221215");
  EXPECT_EQ(tick_label(-0.0, 1), "0.0");
  EXPECT_EQ(tick_label(-1e-17, 2), "0.00");
}

}  // namespace
}  // namespace gs::plot
