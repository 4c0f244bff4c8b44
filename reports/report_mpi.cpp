// SPDX-License-Identifier: MIT
#include "reports/report_mpi.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <functional>

#include "core/error.h"
#include "core/progress.h"
#include "core/sweep/mpi.h"

namespace gs::reports::detail {

namespace {

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T take(const std::string& in, std::size_t& at) {
  if (at + sizeof(T) > in.size()) throw Error("report: a worker's result is truncated");
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

}  // namespace

std::string plan_fingerprint(const std::vector<FigureJob>& jobs) {
  std::string all;
  for (const FigureJob& j : jobs)
    all += fmt::format("{}\t{}\t{}\n{}\n", j.run_id, j.seed_index, j.out_dir, to_toml(j.scenario));
  return fmt::format("{} jobs, {:016x}", jobs.size(), std::hash<std::string>{}(all));
}

std::string encode_job_result(std::size_t index, const RunTable* table, const std::string& error) {
  std::string out = fmt::format("{}\t{}\n", index, error.empty() ? "ok" : "error");
  if (!error.empty()) return out + error;
  const std::uint64_t cols = table ? table->names.size() : 0;
  put(out, cols);
  for (std::uint64_t c = 0; c < cols; ++c) {
    const std::string& name = table->names[c];
    const std::vector<double>& v = table->columns[c];
    put(out, std::uint64_t(name.size()));
    out += name;
    put(out, std::uint64_t(v.size()));
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  return out;
}

std::size_t decode_job_result(const std::string& payload, RunTable& table) {
  const std::size_t tab = payload.find('\t'), nl = payload.find('\n');
  if (tab == std::string::npos || nl == std::string::npos || tab > nl)
    throw Error("report: a worker's result has no header");
  const std::size_t index = std::stoull(payload.substr(0, tab));
  const std::string status = payload.substr(tab + 1, nl - tab - 1);
  if (status == "error") throw Error(payload.substr(nl + 1));
  if (status != "ok") throw Error(fmt::format("report: a worker's result has the status '{}'", status));
  std::size_t at = nl + 1;
  const auto cols = take<std::uint64_t>(payload, at);
  table = RunTable{};
  for (std::uint64_t c = 0; c < cols; ++c) {
    const auto len = take<std::uint64_t>(payload, at);
    if (at + len > payload.size()) throw Error("report: a worker's result is truncated");
    std::string name = payload.substr(at, len);
    at += len;
    const auto n = take<std::uint64_t>(payload, at);
    if (at + n * sizeof(double) > payload.size()) throw Error("report: a worker's result is truncated");
    std::vector<double> v(n);
    std::memcpy(v.data(), payload.data() + at, n * sizeof(double));
    at += n * sizeof(double);
    table.add(std::move(name), std::move(v));
  }
  return index;
}

RunTables run_jobs_on_ranks(const std::vector<FigureJob>& jobs, const FigureRunOptions& options) {
  std::string fp = "ok\n" + plan_fingerprint(jobs);
  sweep::mpi::broadcast(fp);
  RunTables out;
  for (const FigureJob& j : jobs) {
    auto& v = out[j.run_id];
    if (v.size() <= j.seed_index) v.resize(j.seed_index + 1);
  }
  std::vector<std::size_t> pending(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) pending[i] = i;
  Progress progress("simulations", static_cast<long>(jobs.size()), options.quiet);
  long done = 0;
  std::string error;
  sweep::mpi::coordinate(pending, [&](std::string&& payload) {
    RunTable t;
    try {
      const std::size_t i = decode_job_result(payload, t);
      if (i >= jobs.size()) throw Error(fmt::format("report: a worker returned job {} of {}", i, jobs.size()));
      out[jobs[i].run_id][jobs[i].seed_index] = std::move(t);
    } catch (const Error& e) {
      if (error.empty()) error = e.what();
    }
    progress.update(++done);
  });
  progress.finish();
  if (!error.empty()) throw Error(error);
  return out;
}

void serve_jobs(const std::vector<FigureJob>& jobs, const std::string& plan_error, int slots,
                const std::string& worker_name) {
  std::string msg;
  sweep::mpi::broadcast(msg);
  std::string refuse = plan_error;
  if (refuse.empty() && msg != "ok\n" + plan_fingerprint(jobs))
    refuse = fmt::format(
        "report: {} planned other simulations than rank 0 ({} here, {} on rank 0): run every rank "
        "with the same command line and binary",
        worker_name, plan_fingerprint(jobs), msg.substr(msg.find('\n') + 1));
  sweep::mpi::work(
      slots,
      [&](std::size_t i, const std::string&) -> std::string {
        if (!refuse.empty()) return encode_job_result(i, nullptr, refuse);
        if (i >= jobs.size()) return encode_job_result(i, nullptr, fmt::format("report: no job {}", i));
        try {
          RunTable t = run_figure_job(jobs[i]);
          // A job that writes its folder is read back from it; only in-memory runs send their table.
          return encode_job_result(i, jobs[i].out_dir.empty() ? &t : nullptr, "");
        } catch (const Error& e) {
          return encode_job_result(i, nullptr, e.what());
        } catch (const std::exception& e) {
          return encode_job_result(i, nullptr, fmt::format("run '{}': {}", jobs[i].run_id, e.what()));
        }
      },
      worker_name);
}

}  // namespace gs::reports::detail
