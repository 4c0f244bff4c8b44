// SPDX-License-Identifier: MIT
// PNG encoding (zlib levels 1 and 6) and compare() on a 1280x720 RGB frame-like image.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "render/image/compare.h"
#include "render/image/image.h"

namespace {

// A frame-like picture: a grid of discs on a soft gradient. With noise, every pixel also gets a
// deterministic +-3 jitter (the worst case for zlib, like dithered or noisy renders).
gs::render::Image frame(int shift, bool noise = false) {
  std::uint32_t lcg = 12345;
  gs::render::Image img{1280, 720, 3, std::vector<std::uint8_t>(1280 * 720 * 3)};
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 1280; ++x) {
      std::uint8_t* p = img.row(y) + 3 * x;
      const int dx = (x + shift) % 40 - 20, dy = y % 40 - 20;
      const bool disc = dx * dx + dy * dy < 100;
      p[0] = disc ? 220 : static_cast<std::uint8_t>(240 - y / 24);
      p[1] = disc ? 60 : 240;
      p[2] = disc ? 40 : static_cast<std::uint8_t>(235 + x / 256);
      if (noise)
        for (int c = 0; c < 3; ++c) {
          lcg = lcg * 1664525u + 1013904223u;
          p[c] = static_cast<std::uint8_t>(std::clamp(p[c] + static_cast<int>(lcg >> 29) - 3, 0, 255));
        }
    }
  return img;
}

void BM_WritePng1280x720(benchmark::State& state) {
  const auto img = frame(0, state.range(1) != 0);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("gs_bench_" + std::to_string(::getpid()) + ".png")).string();
  for (auto _ : state) gs::render::write_png(path, img, static_cast<int>(state.range(0)));
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove(path);
}
// Args: zlib level, noise (0/1). Wall time includes AtomicFile's fsync; CPU time is the encoding.
BENCHMARK(BM_WritePng1280x720)->ArgsProduct({{1, 6}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_Compare1280x720(benchmark::State& state) {
  const auto a = frame(0);
  const auto b = frame(state.range(0));  // 0: identical pixels; 3: discs shifted by 3 px
  for (auto _ : state) benchmark::DoNotOptimize(gs::render::compare(b, a));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Compare1280x720)->Arg(0)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_PixelSha256_1280x720(benchmark::State& state) {
  const auto a = frame(0);
  for (auto _ : state) benchmark::DoNotOptimize(gs::render::pixel_sha256(a));
}
BENCHMARK(BM_PixelSha256_1280x720)->Unit(benchmark::kMillisecond);

}  // namespace
