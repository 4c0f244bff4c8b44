// SPDX-License-Identifier: MIT
// The values reproducibility rests on: a seed must give the same numbers on every machine and
// with every standard library, or a run's trajectory would change with them.
#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gs {
namespace {

TEST(Random, TheGeneratorIsTheStandardOne) {
  // The C++ standard fixes this: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ULL);
}

TEST(Random, Uniform01IsTheTop53BitsOfOneDraw) {
  std::mt19937_64 g(1), raw(1);
  // Exact: integer arithmetic and a power of two.
  EXPECT_EQ(uniform01(g), 0x1.122deafddb434p-3);  // 0.13387664401253263
  EXPECT_EQ(uniform01(g), 0x1.175c928118c7cp-3);  // 0.13640703636619722
  EXPECT_EQ(uniform01(g), 0x1.ce0b479deb99p-2);   // 0.45121490384453811
  const std::uint64_t first = raw();
  EXPECT_EQ(0x1.122deafddb434p-3, double(first >> 11) / 9007199254740992.0);  // 2^53
  // Its range is [0, 1): the largest draw maps below 1, zero to zero.
  EXPECT_LT(double(~std::uint64_t(0) >> 11) * 0x1.0p-53, 1.0);
}

TEST(Random, Normal01IsBoxMullerOfTwoUniformDraws) {
  std::mt19937_64 g(2016);
  // Each value takes two uniform draws: sqrt(-2 ln(1 - u1)) cos(2 pi u2).
  const double want[] = {-0.26662416776994308, -0.66638064600444236, 0.66194943670688777};
  for (double w : want) EXPECT_NEAR(normal01(g), w, 1e-15);
  std::mt19937_64 a(2016), b(2016);
  const double u1 = uniform01(b), u2 = uniform01(b);
  EXPECT_EQ(normal01(a), std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2 * std::numbers::pi * u2));
  EXPECT_EQ(a(), b());  // exactly two draws consumed
}

}  // namespace
}  // namespace gs
