// SPDX-License-Identifier: MIT
// Where stage 2's friction fit starts (fit/object_stage.cpp).
//
// Why this exists: each friction tried costs a replay of every pushing window (about 65 ms of CPU
// per 5 s window of a 94-robot pack), and contacts make the cost rough at the 0.1-0.3 % level
// between nearby frictions, so Ceres needs a start near the minimum and gains nothing from a fine
// scan. The search walks the lattice mu_k = 0.02 * 2^k, k = 0..7 (0.02 to 2.56, kilobot-sized
// objects on any table): k = 2, 4, 6 (0.08, 0.32, 1.28) together, then the best one's two
// neighbours, then outward while the best lies on the edge of what was scanned. For a unimodal
// cost that brackets the minimum in 5 to 7 frictions (a full scan took 8). Last, the vertex of
// the parabola through the best point and its neighbours (in mu: on the dense-pack bench its
// vertex is 0.297 for a minimum near 0.30, in log mu 0.249), kept only if its cost is lower.
#pragma once

#include <functional>
#include <vector>

namespace gs::fit {

/// The start: a friction (dimensionless) and its cost (sum of squared residuals, m^2).
struct FrictionStart {
  double mu = 0.0;
  double cost = 0.0;
  int evaluated = 0;  ///< frictions whose cost was asked for (each once)
};

/// The plain cost at each friction of `mus`, in order. Frictions come in batches so that the
/// caller can replay them in parallel; no friction is asked for twice.
using BatchCost = std::function<std::vector<double>(const std::vector<double>& mus)>;

/// Brackets the cost's minimum on the lattice and refines it by a parabola (see above). At a
/// lattice end (0.02 or 2.56) the end point is returned as it is.
FrictionStart bracket_friction(const BatchCost& costs);

}  // namespace gs::fit
