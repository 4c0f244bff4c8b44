// SPDX-License-Identifier: MIT
// Executing a sweep's runs: a local thread pool, or MPI ranks (mpi.h), both with dynamic
// hand-out (a worker takes the next run when it becomes free, because runs differ in length).
//
// Both executors take the list of run indices still to do and a RunFn that turns an index into
// the run's journal payload (journal.h); results arrive at the caller's ResultFn, on the calling
// thread, in completion order. Determinism does not depend on the order: a run's seed and values
// follow from its index, and runs.csv is sorted by index.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace gs::sweep {

/// Runs one index and returns its payload. `worker` names who ran it (journal only). Must not throw.
using RunFn = std::function<std::string(std::size_t index, const std::string& worker)>;
/// Receives one payload.
using ResultFn = std::function<void(std::string&& payload)>;

/// Runs `pending` on `jobs` threads (>= 1). on_result is called on the calling thread.
void run_local(const std::vector<std::size_t>& pending, int jobs, const RunFn& fn, const ResultFn& on_result);

/// The default number of local jobs: the hardware threads (at least 1).
int default_jobs();

}  // namespace gs::sweep
