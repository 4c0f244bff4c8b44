// SPDX-License-Identifier: MIT
// Simulation goldens: a hash of the robot and object states at fixed steps, in the manner of
// Box2D's determinism test (test/test_determinism.c hashes body transforms after a fixed number
// of steps and compares against a constant).
//
// Why it exists: a changed controller, parameter or Box2D build must show at once as a changed
// state. The hash is FNV-1a (64 bit) over the IEEE-754 bit patterns of, in order: the step index,
// every robot's x_m and y_m (creation order), and the object's x_m, y_m and theta_rad. Bit
// patterns are only reproducible for the same binary and libm (Box2D 2.4's FAQ: "identical results
// on different binaries and on different platforms? The answer is no"); so next to each hash the
// file keeps a few readable values (object pose, swarm mean, contact count) and a failure prints
// how far they moved, which tells a libm-sized difference (1e-12 m) from a real one (centimetres).
// tests/trajectory_golden_test.cpp is the cross-machine check with tolerances.
//
// File (tests/golden/sim/states.toml), one table per (scenario, step):
//   [states."door@60"]
//   scenario = "door"
//   step = 60
//   fnv1a64 = "9f3c..."          # 16 hex digits
//   object_x_m = ...  object_y_m = ...  object_theta_rad = ...  mean_x_m = ...  mean_y_m = ...
//   n_contact = ...
// Rewritten (other entries kept, under an flock, atomically) when GLOBALSWARM_UPDATE_GOLDEN=1.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/world.h"

namespace gs::tests {

/// FNV-1a, 64 bit (offset basis 14695981039346656037, prime 1099511628211), fed byte by byte
/// in little-endian order of each value's bit pattern.
class Fnv1a64 {
 public:
  void add_u64(std::uint64_t bits);
  void add(double x);  ///< the bit pattern of x (so -0.0 != 0.0, as a determinism test wants)
  void add(std::int64_t x);
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

/// One (scenario, step) state.
struct StateRecord {
  std::string scenario;
  long step = 0;
  std::uint64_t fnv1a64 = 0;
  double object_x_m = 0.0, object_y_m = 0.0, object_theta_rad = 0.0;
  double mean_x_m = 0.0, mean_y_m = 0.0;
  long n_contact = 0;
};

/// "door@60"
std::string state_key(const std::string& scenario, long step);

/// The state of `world` now (world.step_index() is the step).
StateRecord state_record(const std::string& scenario, const gs::World& world);

/// Reads a state file; a missing file is empty. Throws gs::Error "FILE:LINE: field 'F': ..." on a
/// malformed one.
std::map<std::string, StateRecord> read_state_file(const std::string& path);
/// Writes the whole file atomically, entries sorted by key.
void write_state_file(const std::string& path, const std::map<std::string, StateRecord>& entries);

struct StateCheck {
  bool passed = false;
  bool updated = false;
  std::string message;  ///< every mismatch: key, both hashes, how far the readable values moved
};

/// Compares `actual` against the file's entries (each must exist and match bit for bit), or in
/// update mode rewrites those entries (locking <path>.lock so that parallel tests can update).
StateCheck check_states(const std::string& path, const std::vector<StateRecord>& actual, bool update);

/// True iff GLOBALSWARM_UPDATE_GOLDEN=1. Throws gs::Error when it is set while CI is (CI never
/// updates the baselines).
bool update_golden_requested();

/// <source>/tests/golden (compiled in).
std::string golden_dir();

}  // namespace gs::tests
