// SPDX-License-Identifier: MIT
// `globalswarm figure NAME --out DIR`: runs a figure definition's simulations and writes
// DIR/NAME.{png,svg,pdf,csv}, or DIR/NAME.png for a contact sheet (kind = "sheet", which needs an
// OpenGL context: without one the command fails with exit code 2 before it simulates).
// `globalswarm figures` lists the built-in definitions.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <memory>

#include "core/cli/registry.h"
#include "reports/figure_run.h"
#include "reports/sheet_figure.h"

namespace {

struct FigureArgs {
  std::string name, out;
  bool quick = false, quiet = false;
  int jobs = 0;
};

void setup_figure(CLI::App& app) {
  auto a = std::make_shared<FigureArgs>();
  auto* cmd = app.add_subcommand("figure", "Render one figure of the paper from fresh simulations");
  cmd->add_option("name", a->name, "A built-in figure (see `globalswarm figures`) or a figure definition .toml")
      ->required();
  cmd->add_option("--out", a->out,
                  "Output directory (created); writes NAME.png, .svg, .pdf and .csv (a contact sheet: NAME.png)")
      ->required();
  cmd->add_flag("--quick", a->quick, "Shorter runs and fewer seeds (the definition's quick_duration_s, quick_seeds)");
  cmd->add_option("--jobs", a->jobs, "Parallel simulations (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", a->quiet, "No progress line");
  cmd->callback([a] {
    gs::reports::FigureSpec spec = gs::reports::load_figure_spec(a->name);
    gs::reports::FigureRunOptions opt;
    opt.quick = a->quick;
    opt.jobs = a->jobs;
    opt.quiet = a->quiet;
    const bool sheet = spec.kind == gs::reports::FigureKind::sheet;
    for (const std::string& p :
         sheet ? gs::reports::render_sheet_figure(spec, a->out, opt) : gs::reports::render_figure(spec, a->out, opt))
      if (!a->quiet) fmt::print("{}\n", p);
  });
}

void setup_figures(CLI::App& app) {
  auto* cmd = app.add_subcommand("figures", "List the built-in figure definitions");
  cmd->callback([] {
    for (const auto& b : gs::reports::builtin_figures()) {
      gs::reports::FigureSpec f = gs::reports::parse_figure_spec(b.toml, std::string("builtin:") + b.name);
      fmt::print("{:8} {}\n", f.name, f.title);
    }
  });
}

}  // namespace

GS_REGISTER_COMMAND(figure, 60, setup_figure);
GS_REGISTER_COMMAND(figures, 61, setup_figures);
