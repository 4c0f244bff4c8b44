// SPDX-License-Identifier: MIT
// The report's simulations over MPI ranks (`mpirun -n K globalswarm report`), as `globalswarm
// sweep` spreads its runs (core/sweep/mpi.h: rank 0 coordinates, ranks 1..K-1 work, with dynamic
// hand-out). Internal to the reports module (report.cpp).
//
// Every rank plans the same jobs from the same options (the plan is a pure function of them and
// of the embedded definitions); rank 0 broadcasts a fingerprint of its plan, and a worker whose
// plan differs answers every job with an error instead of running it. A worker writes a claim
// or sheet run's files into the report's folder itself (the ranks share the file system, as a
// sweep's do) and sends back an in-memory run's table, bit for bit. Rank 0 then draws, computes
// the claims and writes the page exactly as without MPI, so the report is the same.
#pragma once

#include <string>
#include <vector>

#include "reports/figure_run.h"

namespace gs::reports::detail {

/// A fingerprint of the plan: the jobs' ids, seeds, folders and resolved scenarios.
std::string plan_fingerprint(const std::vector<FigureJob>& jobs);

/// A job's result as an MPI payload: "INDEX\tok\n" and the table's columns in binary (a job that
/// writes a folder sends no table), or "INDEX\terror\n" and the message.
std::string encode_job_result(std::size_t index, const RunTable* table, const std::string& error);
/// Decodes a payload: its index, and the table (or throws gs::Error with the worker's message,
/// or on a malformed payload).
std::size_t decode_job_result(const std::string& payload, RunTable& table);

/// Rank 0: broadcasts the plan's fingerprint, hands the jobs out to the worker ranks and
/// returns their tables, as run_figure_jobs() does (progress on a terminal unless quiet).
RunTables run_jobs_on_ranks(const std::vector<FigureJob>& jobs, const FigureRunOptions& options);

/// A worker rank: receives rank 0's fingerprint and runs what it hands out of `jobs` on `slots`
/// threads. `plan_error`: this rank could not plan (every job is answered with it).
void serve_jobs(const std::vector<FigureJob>& jobs, const std::string& plan_error, int slots,
                const std::string& worker_name);

}  // namespace gs::reports::detail
