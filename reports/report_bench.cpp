// SPDX-License-Identifier: MIT
// Wall time of the whole figure report (its speed target): write_report() as `globalswarm
// report --out DIR [--quick]` runs it, all cores, into a temporary folder. One iteration each
// (a full report takes minutes). Targets on the 2-core machine: the full report (every claim over
// 30 seeds) in under 600 s, --quick (5 seeds) in under 60 s; the counters report the target and
// whether this run met it, and the wall seconds of each stage.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "reports/report.h"

namespace {

void BM_Report(benchmark::State& state) {
  const bool quick = state.range(0) != 0;
  const double target_s = quick ? 60.0 : 600.0;
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("gs_report_bench_" + std::to_string(::getpid()))).string();
  gs::reports::ReportResult r;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    gs::reports::ReportOptions o;
    o.out_dir = dir;
    o.quick = quick;
    o.quiet = true;
    r = gs::reports::write_report(o);
    state.SetIterationTime(r.wall_s);
  }
  state.counters["wall_s"] = r.wall_s;
  state.counters["target_s"] = target_s;
  state.counters["within_target"] = r.wall_s < target_s ? 1 : 0;
  for (const auto& [stage, s] : r.stages_s) state.counters[stage + "_s"] = s;
  state.SetLabel(quick ? "--quick" : "full");
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_Report)->Arg(1)->Arg(0)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace
