// SPDX-License-Identifier: MIT
// `globalswarm compare-images EXPECTED.png ACTUAL.png [--max-delta D] [--max-fraction F] [--diff OUT.png]`
// The golden comparator on two files (see render/image/compare.h for the metrics).
// Exit code: 0 same within tolerance, 1 different, 2 error (unreadable PNG, bad option).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <memory>
#include <string>

#include "core/cli/registry.h"
#include "core/error.h"
#include "render/image/compare.h"
#include "render/image/image.h"

namespace {

struct Args {
  std::string expected, actual, diff;
  gs::render::CompareOptions options;
};

void run(const Args& a) {
  if (a.options.max_delta < 0 || a.options.max_delta > 255)
    throw gs::Error(fmt::format("--max-delta {} is outside 0..255", a.options.max_delta));
  if (!(a.options.max_fraction >= 0.0 && a.options.max_fraction <= 1.0))
    throw gs::Error(fmt::format("--max-fraction {} is outside 0..1", a.options.max_fraction));
  const gs::render::Image expected = gs::render::read_png(a.expected);
  const gs::render::Image actual = gs::render::read_png(a.actual);
  const auto r = gs::render::compare(actual, expected, a.options);
  fmt::print("expected: {} ({}x{})\nactual:   {} ({}x{})\n{}\n", a.expected, expected.width, expected.height, a.actual,
             actual.width, actual.height, r.message);
  if (!a.diff.empty()) {
    gs::render::write_png(a.diff, gs::render::diff_image(actual, expected, a.options));
    fmt::print("diff:     {}\n", a.diff);
  }
  gs::cli::set_exit_code(r.passed ? 0 : 1);
}

void setup(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "compare-images",
      "Compare two PNGs by decoded RGB pixels (alpha dropped); exit 0 same within tolerance, 1 different, 2 error");
  cmd->add_option("expected", args->expected, "Expected (baseline) PNG")->required();
  cmd->add_option("actual", args->actual, "Actual PNG")->required();
  cmd->add_option("--max-delta", args->options.max_delta,
                  "Largest tolerated per-channel difference, 0-255 (default 2)");
  cmd->add_option("--max-fraction", args->options.max_fraction,
                  "Largest tolerated fraction of differing pixels (default 0.001 = 0.1%)");
  cmd->add_option("--diff", args->diff, "Write a diff image here (expected faded, differences in red)");
  cmd->callback([args] { run(*args); });
}

}  // namespace
GS_REGISTER_COMMAND(compare_images, 60, setup);
