// SPDX-License-Identifier: MIT
// `globalswarm version`: prints the version and the versions of the libraries linked in.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "core/cli/registry.h"
#include "core/version.h"

namespace {
void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the version of globalswarm and of its libraries");
  cmd->callback([] {
    fmt::print("globalswarm {}\nBox2D 2.4.1 (Debian libbox2d-dev)\nfmt {}\nCLI11 {}\n", gs::kVersion, FMT_VERSION,
               CLI11_VERSION);
  });
}
}  // namespace
GS_REGISTER_COMMAND(version, 90, setup);
