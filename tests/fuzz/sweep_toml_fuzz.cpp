// SPDX-License-Identifier: MIT
// Sweep files (core/sweep/sweep_def.h) through the real parser and validator, then, for an
// accepted sweep on a built-in scenario, the first runs' scenarios (base + parameter overrides
// + seed) through the scenario loader, as `globalswarm sweep` does before it starts a run.
// Paths are not followed (a path scenario would read files outside the input).
// Properties: run_spec(i) lies inside the sweep (point < points(), one value per parameter) and
// is the same when asked twice.
#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/sweep/sweep_def.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {

int sweep_toml(const std::uint8_t* data, std::size_t size) {
  sweep::SweepDef def;
  try {
    def = sweep::parse_sweep(std::string(as_text(data, size)), "fuzz-sweep.toml");
  } catch (const gs::Error&) {
    return 0;
  }
  const std::size_t runs = def.runs();
  GS_FUZZ_CHECK(runs >= def.points() || def.seeds_per_point() == 0, "runs = points x seeds");
  bool builtin = false;
  for (const auto& b : builtin_scenarios()) builtin = builtin || def.scenario == b.name;
  std::string base;
  if (builtin) {
    try {
      base = sweep::resolve_base_scenario(def, Scratch::get().dir());
    } catch (const gs::Error&) {
      return 0;  // a fixed override the scenario rejects
    }
  }
  for (std::size_t i = 0; i < std::min<std::size_t>(runs, 4); ++i) {
    const sweep::RunSpec a = sweep::run_spec(def, i), b = sweep::run_spec(def, i);
    GS_FUZZ_CHECK(a.index == i && a.point < def.points(), "a run lies inside the sweep");
    GS_FUZZ_CHECK(a.values.size() == def.parameters.size(), "one value per parameter");
    GS_FUZZ_CHECK(a.values == b.values && a.seed == b.seed && a.overrides == b.overrides, "runs are deterministic");
    if (!base.empty()) {
      try {
        (void)sweep::run_scenario_of(base, a);
      } catch (const gs::Error&) {
        // a parameter value the scenario rejects: that run is recorded as failed
      }
    }
  }
  return 0;
}

}  // namespace gs::fuzz
