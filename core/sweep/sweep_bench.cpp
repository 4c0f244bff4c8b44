// SPDX-License-Identifier: MIT
// Sweep throughput and the coordinator's overhead per run.
//
//   BM_SweepDoor/jobs:N   20 door runs of 2 s (144 robots) on N threads, through the whole engine
//                         (journal, runs.csv, aggregate.csv): items/s = runs per second. The
//                         scaling target is jobs:2 / jobs:1 >= 1.8 on a 2-core machine.
//   BM_SweepDispatch      2,000 runs whose run function does nothing but format its row: the
//                         cost per run of hand-out, journal append (write(2) per run, fdatasync
//                         every 0.5 s) and bookkeeping; target < 1 ms per run.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "core/sweep/journal.h"
#include "core/sweep/results.h"
#include "core/sweep/sweep.h"

namespace {

using namespace gs::sweep;

std::string temp_dir(const char* name) {
  auto d =
      std::filesystem::temp_directory_path() / (std::string("gs_sweep_bench_") + name + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

void BM_SweepDoor(benchmark::State& state) {
  const std::string text = R"([sweep]
scenario = "door"
overrides = ["run.duration_s=2"]
seeds = 10
[[parameter]]
key = "controller.torque.C"
values = [0.5, 0.75]
[outputs]
summary = ["outcome.rotation_deg"]
)";
  SweepDef def = parse_sweep(text, "bench.toml");
  const std::string base = resolve_base_scenario(def, "");
  SweepOptions o;
  o.quiet = true;
  o.jobs = int(state.range(0));
  for (auto _ : state) {
    o.out_dir = temp_dir("door");
    execute_sweep(def, text, base, o);
    std::filesystem::remove_all(o.out_dir);
  }
  state.SetItemsProcessed(state.iterations() * long(def.runs()));
}
BENCHMARK(BM_SweepDoor)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_SweepDispatch(benchmark::State& state) {
  const std::string text = R"([sweep]
scenario = "door"
seeds = 2000
[outputs]
summary = ["outcome.rotation_deg"]
)";
  SweepDef def = parse_sweep(text, "bench.toml");
  const std::string base = "# not simulated\n";
  RunFn fn = [&def](std::size_t i, const std::string& w) {
    return journal_payload(format_row(def, run_spec(def, i), {double(i)}, ""), 0.0, w);
  };
  SweepOptions o;
  o.quiet = true;
  o.jobs = int(state.range(0));
  for (auto _ : state) {
    o.out_dir = temp_dir("dispatch");
    execute_sweep(def, text, base, o, &fn);
    std::filesystem::remove_all(o.out_dir);
  }
  state.SetItemsProcessed(state.iterations() * long(def.runs()));
  // Wall seconds per run (shown as e.g. "57us").
  state.counters["per_run"] = benchmark::Counter(double(def.runs()) * double(state.iterations()),
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SweepDispatch)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
