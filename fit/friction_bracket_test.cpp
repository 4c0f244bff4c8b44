// SPDX-License-Identifier: MIT
// The start of stage 2's friction fit on costs whose minimum is known.
#include "fit/friction_bracket.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace gs::fit {
namespace {

// A cost function that counts how often each friction is asked for and records the batches.
struct Counted {
  explicit Counted(std::function<double(double)> cost) : f(std::move(cost)) {}
  std::function<double(double)> f;
  std::map<double, int> asked;
  std::vector<std::size_t> batches;
  BatchCost batch() {
    return [this](const std::vector<double>& mus) {
      batches.push_back(mus.size());
      std::vector<double> c;
      for (double m : mus) {
        ++asked[m];
        c.push_back(f(m));
      }
      return c;
    };
  }
};

TEST(FrictionBracket, FindsTheVertexOfAParabolaFromSixFrictions) {
  Counted c{[](double mu) { return 2e-3 + 0.05 * (mu - 0.3) * (mu - 0.3); }};
  const FrictionStart s = bracket_friction(c.batch());
  // The lattice brackets 0.3 by 0.16, 0.32, 0.64; a parabola through three points of a parabola is it.
  EXPECT_NEAR(s.mu, 0.3, 1e-12);
  EXPECT_NEAR(s.cost, 2e-3, 1e-15);
  EXPECT_EQ(s.evaluated, 6);  // 0.08, 0.32, 1.28; 0.16, 0.64; the vertex
  EXPECT_EQ(c.batches, (std::vector<std::size_t>{3, 2, 1}));
  for (const auto& [mu, n] : c.asked) EXPECT_EQ(n, 1) << "friction " << mu << " asked for twice";
}

TEST(FrictionBracket, WalksOutwardToAMinimumNearTheLowEnd) {
  // Minimum at 0.05, between lattice points 0.04 and 0.08: the walk goes 0.08 -> 0.04 -> 0.02.
  Counted c{[](double mu) { return std::pow(std::log(mu / 0.05), 2); }};
  const FrictionStart s = bracket_friction(c.batch());
  EXPECT_GT(s.mu, 0.04);
  EXPECT_LT(s.mu, 0.08);
  EXPECT_LT(s.cost, c.f(0.04));
  EXPECT_LT(s.cost, c.f(0.08));
  EXPECT_TRUE(c.asked.count(0.02));  // the bracket needed the lattice's first point
  EXPECT_FALSE(c.asked.count(2.56));
}

TEST(FrictionBracket, StopsAtTheLatticeEndsWithoutAVertex) {
  Counted low{[](double mu) { return mu; }};
  const FrictionStart a = bracket_friction(low.batch());
  EXPECT_DOUBLE_EQ(a.mu, 0.02);
  EXPECT_DOUBLE_EQ(a.cost, 0.02);
  EXPECT_EQ(a.evaluated, 6);  // 0.08, 0.32, 1.28; 0.04, 0.16; 0.02
  Counted high{[](double mu) { return -mu; }};
  const FrictionStart b = bracket_friction(high.batch());
  EXPECT_DOUBLE_EQ(b.mu, 2.56);
  EXPECT_EQ(b.evaluated, 5);  // 0.08, 0.32, 1.28; 0.64, 2.56
}

TEST(FrictionBracket, KeepsTheLatticePointWhenARoughCostMakesTheVertexWorse) {
  // A parabola with its minimum at 0.3 plus a spike just at the vertex: the vertex is tried and
  // rejected, the best lattice point is kept.
  Counted c{[](double mu) { return 1e-3 + 0.05 * (mu - 0.3) * (mu - 0.3) + (std::abs(mu - 0.3) < 1e-6 ? 1.0 : 0.0); }};
  const FrictionStart s = bracket_friction(c.batch());
  EXPECT_DOUBLE_EQ(s.mu, 0.32);
  EXPECT_EQ(s.evaluated, 6);
}

}  // namespace
}  // namespace gs::fit
