// SPDX-License-Identifier: MIT
// The report's figures drawn from the claims (claims.json), not from a figure definition: the
// door's C sweep as a band with its optimum.
//
// Why it exists: these figures show what the claims measured over many seeds, so they are built
// from the claims' numbers themselves; a figure definition (reports/figures/) runs its own
// simulations instead.
#pragma once

#include <nlohmann/json.hpp>

#include "reports/plot/plot.h"

namespace gs::reports {

/// The C sweep of compute_claims()["door"]: the mean turning rate at each C with its interval as
/// a band, the pushing points marked, and the optimum with its bootstrap interval shaded.
plot::Figure door_band_figure(const nlohmann::json& claims);

}  // namespace gs::reports
