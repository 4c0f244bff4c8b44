// SPDX-License-Identifier: MIT
// Round trip of `L <mask> <seq>` -> `OK` through the serial driver and the fake firmware on a
// pseudo-terminal (the host-side cost of one acknowledged light command, no UART time).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "hardware/fake_firmware.h"
#include "hardware/light_rig.h"

namespace {

gs::hardware::FakeFirmwareOptions fake_at(const std::string& link) {
  gs::hardware::FakeFirmwareOptions o;
  o.link_path = link;
  return o;
}

void BM_LightRigSetMaskRoundTrip(benchmark::State& state) {
  char tmpl[] = "/tmp/gs-bench-XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  {
    gs::hardware::FakeFirmware fw(fake_at(dir + "/rig"));
    gs::hardware::LightRigOptions o;
    o.ready_wait_s = 0.5;
    o.keepalive_period_s = 0;  // measure our commands only
    gs::hardware::LightRig rig(fw.path(), o);
    std::uint8_t m = 0;
    for (auto _ : state) {
      rig.set_mask(++m);
      benchmark::DoNotOptimize(m);
    }
    state.counters["retries"] = double(rig.stats().retries);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_LightRigSetMaskRoundTrip)->Unit(benchmark::kMicrosecond)->MinTime(0.5)->UseRealTime();

}  // namespace
