// SPDX-License-Identifier: MIT
// `globalswarm discrepancies [--out FILE]`: the table of differences between the paper, the
// original simulations and globalswarm (reports/discrepancies.toml) as Markdown, on stdout or
// written to FILE. docs/discrepancies.md is its output, committed:
//   globalswarm discrepancies --out docs/discrepancies.md
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "core/cli/registry.h"
#include "reports/discrepancies.h"

namespace {

void setup_discrepancies(CLI::App& app) {
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "discrepancies", "Print where the paper, the original simulations and globalswarm differ (Markdown table)");
  cmd->add_option("--out", *out, "Write the Markdown to this file (e.g. docs/discrepancies.md) instead of stdout");
  cmd->callback([out] {
    const std::string md = gs::reports::discrepancies_markdown(gs::reports::discrepancies());
    if (out->empty()) fmt::print("{}", md);
    else gs::write_file_atomic(*out, md);
  });
}

}  // namespace

GS_REGISTER_COMMAND(discrepancies, 63, setup_discrepancies);
