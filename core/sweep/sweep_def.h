// SPDX-License-Identifier: MIT
// A sweep: many runs of one base scenario over parameter values and seeds.
//
// Why it exists: mapping a controller over its parameters (C from 0.3 L to 1.0 L, x 100 noisy
// seeds, x several swarm sizes) is thousands of independent runs. A SweepDef says which runs,
// in a fixed order, so that the same file gives the same runs.csv on one thread, on a pool, or
// over MPI ranks: run i always has the same parameter values and the same seed, whoever runs it.
//
// The file format is documented in core/sweep/README.md. Every error names FILE:LINE and the key
// (gs::input_error).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace gs::sweep {

/// One value a parameter takes: an integer, a float, a boolean or a string, as written in TOML
/// (robots.count needs an integer, controller.torque.law a string).
struct Value {
  enum class Kind { integer, real, boolean, text };
  Kind kind = Kind::real;
  long long i = 0;
  double x = 0;
  bool b = false;
  std::string s;

  /// The text of the value in runs.csv (shortest round-trip form for floats).
  std::string csv() const;
  /// The value as a TOML literal for a "key=value" scenario override.
  std::string toml() const;
  /// Numeric value (booleans as 0/1); nullopt for strings.
  std::optional<double> number() const;
  bool operator==(const Value& o) const = default;
};

struct ParameterDef {
  std::string key;            ///< a scenario key, e.g. "controller.torque.C"
  std::vector<Value> values;  ///< in sweep order
  long line = 0;              ///< where it was defined (messages)
  /// Taken together with the parameter before it (one [[parameter]] with keys = [...] and tuple
  /// values, e.g. a list of poses x, y, theta): its i-th value goes with that one's i-th value,
  /// and the group is crossed with the other parameters as one factor.
  bool with_previous = false;
};

/// A value kept per run: a dotted path into summary.json, e.g. "outcome.rotation_deg" or
/// "outcome.targets.0.reached_s" (array elements by index).
struct OutputDef {
  std::string path;
  long line = 0;
};

enum class Combine { product, zip };

struct SweepDef {
  std::string source;                  ///< the sweep file (messages)
  std::string name;                    ///< [sweep] name; default: the file's stem
  std::string scenario;                ///< base scenario as written: a built-in name or a TOML path
  std::vector<std::string> overrides;  ///< fixed "key=value" overrides applied to every run
  std::vector<ParameterDef> parameters;
  Combine combine = Combine::product;
  std::uint64_t seed = 1;                ///< the sweep's seed; run seeds derive from it and the run index
  int seeds = 1;                         ///< runs per parameter point (when seed_list is empty)
  std::vector<std::uint64_t> seed_list;  ///< explicit scenario seeds per point, instead of derived ones
  std::vector<OutputDef> outputs;
  bool trajectory = false;  ///< also write each run's files to DIR/runs/NNNNNN/
  std::vector<double> quantiles = {0.05, 0.5, 0.95};
  long scenario_line = 0;

  /// Number of parameter points (combinations of values).
  std::size_t points() const;
  std::size_t seeds_per_point() const { return seed_list.empty() ? std::size_t(seeds) : seed_list.size(); }
  std::size_t runs() const { return points() * seeds_per_point(); }
};

/// Parses and validates a sweep file's text (the base scenario is not loaded here).
SweepDef parse_sweep(const std::string& toml_text, const std::string& source);
/// Reads and parses a sweep file.
SweepDef load_sweep_file(const std::string& path);

/// splitmix64 (Steele, Lea & Flood 2014): a 64-bit mixing step.
std::uint64_t splitmix64(std::uint64_t x);
/// The scenario seed of run `index`: splitmix64(splitmix64(sweep_seed) + index), kept to its
/// top 53 bits so that it is exact as a double and a TOML integer.
std::uint64_t derived_seed(std::uint64_t sweep_seed, std::uint64_t run_index);

/// One run of the sweep, fully determined by its index.
struct RunSpec {
  std::size_t index = 0;
  std::size_t point = 0;               ///< parameter point (row of aggregate.csv)
  std::vector<Value> values;           ///< one per parameter
  std::uint64_t seed = 0;              ///< run.seed of the scenario
  std::vector<std::string> overrides;  ///< parameter overrides, "key=value"
};

/// Run `index` (0 <= index < runs()): point = index / seeds_per_point, seed slot = index % it.
/// Product order: the first parameter (or group taken together) varies slowest.
RunSpec run_spec(const SweepDef& def, std::size_t index);
/// The parameter values of one point.
std::vector<Value> point_values(const SweepDef& def, std::size_t point);

/// The base scenario with the fixed overrides, as resolved TOML text with every key
/// (TomlKeys::all): a parameter may change the controller type or a mode, and must then find the
/// base's settings for it. `sweep_dir` resolves a relative scenario path (tried before the
/// working directory). Errors name the sweep file, the line and 'sweep.scenario' /
/// 'sweep.overrides'. Warnings of the scenario and the fixed overrides (an old key, a setting the
/// scenario does not read) go to `warnings`, or to stderr when it is null.
std::string resolve_base_scenario(const SweepDef& def, const std::string& sweep_dir,
                                  ScenarioWarnings* warnings = nullptr);

/// The warnings the parameters' keys give on the base (an old key, a key the base scenario does
/// not read), once per parameter rather than once per run, named by the sweep file's line of the
/// parameter. Each parameter is tried with its first value.
ScenarioWarnings parameter_warnings(const SweepDef& def, const std::string& base_toml);

/// The scenario of one run: base TOML + parameter overrides + seed. Throws gs::Error when a
/// parameter value fails the scenario's validation (the run is then recorded as failed).
/// Warnings are dropped here (parameter_warnings gives them once).
Scenario run_scenario_of(const std::string& base_toml, const RunSpec& spec);

/// Whether a sweep directory written by an older globalswarm, whose base_scenario.toml
/// (`stored_base_toml`) is in older scenario keys, holds the runs of this sweep: the journal's
/// `stored_fingerprint` is this sweep's fingerprint over the stored base, and the stored base
/// reads as `base_toml`. Lets --resume continue such a directory.
bool same_sweep_in_older_keys(const SweepDef& def, const std::string& base_toml, const std::string& stored_base_toml,
                              const std::string& stored_fingerprint);

/// A fingerprint of everything that determines the runs and the columns of runs.csv (FNV-1a
/// 64 of a canonical text, hex): --resume refuses a DIR made by a different sweep.
std::string fingerprint(const SweepDef& def, const std::string& base_toml);

/// FNV-1a 64-bit hash.
std::uint64_t fnv1a64(std::string_view s);

}  // namespace gs::sweep
