// SPDX-License-Identifier: MIT
// The random numbers that reproducibility depends on: the random start layout, the Brownian
// force, the kilobots' heading noise and a recording's tracking imperfections all draw from
// std::mt19937_64 through these two functions.
//
// Why they exist: std::mt19937_64's sequence is fixed by the standard, but the distributions of
// <random> (std::uniform_real_distribution, std::normal_distribution) are implementation-defined,
// so the same seed could give another trajectory under another standard library. These are
// written out, and random_test.cpp pins their values.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

namespace gs {

/// A double in [0, 1) from the top 53 bits of one draw.
inline double uniform01(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }

/// A standard normal deviate (Box-Muller, the cosine branch) from two uniform01 draws.
inline double normal01(std::mt19937_64& g) {
  const double u1 = 1.0 - uniform01(g), u2 = uniform01(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

}  // namespace gs
