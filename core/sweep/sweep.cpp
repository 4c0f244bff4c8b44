// SPDX-License-Identifier: MIT
#include "core/sweep/sweep.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/run.h"
#include "core/sweep/journal.h"
#include "core/sweep/mpi.h"
#include "core/sweep/results.h"

namespace gs::sweep {
namespace {

std::string runs_csv_text(const SweepDef& def, const std::map<std::size_t, std::string>& rows) {
  std::string t = runs_header(def) + "\n";
  for (const auto& [i, r] : rows) t += r + "\n";
  return t;
}

}  // namespace

void preflight(const SweepDef& def, const std::string& base_toml) {
  Scenario s;
  try {
    s = run_scenario_of(base_toml, run_spec(def, 0));
  } catch (const Error&) {
    s = load_scenario_text(base_toml, "sweep base scenario");
  }
  s.run.duration_s = s.physics.dt_s;
  RunOptions o;
  o.quiet = true;
  check_outputs(def, run_scenario(s, o).summary);
}

RunFn simulation_fn(const SweepDef& def, const std::string& base_toml, const std::string& out_dir) {
  return [&def, &base_toml, out_dir](std::size_t index, const std::string& worker) {
    double wall_s = 0;
    std::string row = run_row(def, base_toml, run_spec(def, index), out_dir, &wall_s);
    return journal_payload(row, wall_s, worker);
  };
}

void write_runs_csv(const SweepDef& def, const std::string& journal_path, const std::string& out_path) {
  auto j = parse_journal(read_file(journal_path), journal_path);
  write_file_atomic(out_path, runs_csv_text(def, j.rows));
}

SweepReport execute_sweep(const SweepDef& def, const std::string& sweep_text, const std::string& base_toml,
                          const SweepOptions& opt, const RunFn* custom_fn, int mpi_workers) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.out_dir.empty()) throw Error("sweep: --out DIR is required");
  if (!custom_fn) preflight(def, base_toml);
  make_dirs(opt.out_dir);
  const std::string journal_path = opt.out_dir + "/journal.log";
  const std::string fp = fingerprint(def, base_toml);
  SweepReport rep;
  rep.runs = def.runs();

  std::map<std::size_t, std::string> rows;
  std::size_t valid_bytes = 0;
  const bool exists = std::filesystem::exists(journal_path);
  if (exists && !opt.resume)
    throw Error(fmt::format("{} already holds a sweep ({}): pass --resume to continue it, or choose another --out",
                            opt.out_dir, journal_path));
  if (exists) {
    auto j = parse_journal(read_file(journal_path), journal_path);
    // A directory begun before the scenario keys changed stores its base in the older keys, and
    // its fingerprint over that text: the same runs if that base reads as this one.
    const std::string stored_base = opt.out_dir + "/base_scenario.toml";
    const bool older_keys = j.fingerprint != fp && j.runs == rep.runs && std::filesystem::exists(stored_base) &&
                            same_sweep_in_older_keys(def, base_toml, read_file(stored_base), j.fingerprint);
    if ((j.fingerprint != fp && !older_keys) || j.runs != rep.runs)
      throw Error(
          fmt::format("{}: made by a different sweep (fingerprint {}, {} runs; this sweep: {}, {} runs); "
                      "--resume needs the same sweep file and base scenario",
                      journal_path, j.fingerprint, j.runs, fp, rep.runs));
    if (older_keys && !opt.quiet)
      fmt::print(stderr,
                 "sweep: {} was begun with the older scenario keys (its base_scenario.toml); its base reads as "
                 "this sweep's, so it continues\n",
                 opt.out_dir);
    rows = std::move(j.rows);
    valid_bytes = j.valid_bytes;
    if (j.rejected && !opt.quiet)
      fmt::print(stderr, "sweep: {}: ignored {} incomplete or damaged line(s); those runs are redone\n", journal_path,
                 j.rejected);
  } else {
    write_file_atomic(opt.out_dir + "/sweep.toml", sweep_text);
    write_file_atomic(opt.out_dir + "/base_scenario.toml", base_toml);
  }
  rep.done_before = rows.size();

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < rep.runs; ++i)
    if (!rows.count(i)) pending.push_back(i);

  Journal journal(journal_path, journal_header(fp, rep.runs), exists, valid_bytes, opt.sync_interval_s);
  RunFn default_fn;
  if (!custom_fn) default_fn = simulation_fn(def, base_toml, opt.out_dir);
  const RunFn& fn = custom_fn ? *custom_fn : default_fn;

  Progress progress(fmt::format("sweep {}", def.name), long(pending.size()), opt.quiet);
  auto last_rebuild = std::chrono::steady_clock::now();
  const std::string runs_path = opt.out_dir + "/runs.csv";
  ResultFn on_result = [&](std::string&& payload) {
    const auto h0 = std::chrono::steady_clock::now();
    journal.append(payload);
    const std::size_t i = payload_index(payload);
    payload.resize(payload.rfind('\t', payload.rfind('\t') - 1));  // the row: drop wall_s and worker
    rows.emplace(i, std::move(payload));
    ++rep.executed;
    progress.update(long(rep.executed));
    if (opt.write_results &&
        std::chrono::steady_clock::now() - last_rebuild > std::chrono::duration<double>(opt.rebuild_interval_s)) {
      write_file_atomic(runs_path, runs_csv_text(def, rows));
      last_rebuild = std::chrono::steady_clock::now();
    }
    rep.coordinator_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - h0).count();
  };

  if (mpi_workers > 0) {
    rep.executor = fmt::format("MPI: {} worker rank{}", mpi_workers, mpi_workers > 1 ? "s" : "");
    mpi::coordinate(pending, on_result);
  } else {
    const int jobs = opt.jobs > 0 ? opt.jobs : default_jobs();
    rep.executor = fmt::format("{} thread{}", jobs, jobs > 1 ? "s" : "");
    run_local(pending, jobs, fn, on_result);
  }
  journal.sync();
  progress.finish();

  if (opt.write_results) {
    write_file_atomic(runs_path, runs_csv_text(def, rows));
    rep.files.push_back(runs_path);
    std::vector<RunRow> parsed;
    parsed.reserve(rows.size());
    for (const auto& [i, r] : rows) parsed.push_back(parse_row(def, r));
    for (const auto& r : parsed) rep.failed += r.ok ? 0 : 1;
    SweepResults res = aggregate(def, std::move(parsed), opt.out_dir);
    write_file_atomic(opt.out_dir + "/aggregate.csv", aggregate_csv(res));
    rep.files.push_back(opt.out_dir + "/aggregate.csv");
    for (const auto& w : result_writers())
      if (w.write)
        for (auto& f : w.write(res)) rep.files.push_back(std::move(f));
  }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

SweepReport run_sweep_file(const std::string& path, const SweepOptions& opt) {
  auto load = [&](std::string& text, std::string& base) {
    text = read_file(path);
    SweepDef def = parse_sweep(text, path);
    base = resolve_base_scenario(def, std::filesystem::path(path).parent_path().string());
    for (const auto& w : parameter_warnings(def, base)) fmt::print(stderr, "globalswarm: warning: {}\n", w.text());
    return def;
  };
  if (!mpi::built() && mpi::launched() && mpi::launcher_size() > 1)
    // Every rank is its own process here: running anyway would run the whole sweep once per rank
    // into the same DIR (or, on rank 0 only, leave the allocation idle). So every rank refuses
    // before touching DIR, and the launcher reports the non-zero exit.
    throw Error(fmt::format(
        "sweep: this is rank {} of {} of an MPI launch (mpirun, mpiexec or srun), but this globalswarm was built "
        "without MPI: every rank would run the whole sweep into {}. Rebuild with MPI (libopenmpi-dev, cmake "
        "-DGS_WITH_MPI=ON), or run it once without the launcher: globalswarm sweep {} --out {} --jobs N",
        mpi::launcher_rank(), mpi::launcher_size(), opt.out_dir, path, opt.out_dir));
  if (!mpi::launched() || !mpi::built()) {
    std::string text, base;
    SweepDef def = load(text, base);
    return execute_sweep(def, text, base, opt);
  }

  mpi::Session session;
  if (session.size() == 1) {
    std::string text, base;
    SweepDef def = load(text, base);
    return execute_sweep(def, text, base, opt);
  }
  // Rank 0 reads the files and broadcasts them, so workers need no access to the sweep file's
  // directory: "<status>\n" + error or (path, sweep text, base scenario) separated by \0.
  std::string msg;
  SweepDef def;
  std::string text, base, error;
  if (session.rank() == 0) {
    try {
      def = load(text, base);
      preflight(def, base);  // before the workers are told to start
      msg = "ok\n" + text + std::string(1, '\0') + base;
    } catch (const Error& e) {
      error = e.what();
      msg = "error\n";
    }
  }
  mpi::broadcast(msg);
  if (msg.rfind("error\n", 0) == 0) {
    if (session.rank() == 0) throw Error(error);
    return {};
  }
  if (session.rank() != 0) {
    const auto z = msg.find('\0');
    text = msg.substr(3, z - 3);
    base = msg.substr(z + 1);
    def = parse_sweep(text, path);
    const std::string name = fmt::format("rank{}", session.rank());
    mpi::work(opt.jobs > 0 ? opt.jobs : 1, simulation_fn(def, base, opt.out_dir), name);
    return {};
  }
  try {
    return execute_sweep(def, text, base, opt, nullptr, session.size() - 1);
  } catch (const Error& e) {
    fmt::print(stderr, "globalswarm: error: {}\n", e.what());
    std::fflush(stderr);
    session.abort(2);
  }
}

}  // namespace gs::sweep
