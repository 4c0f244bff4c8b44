// SPDX-License-Identifier: MIT
// globalswarm: the command-line entry point. The commands themselves live in the modules
// (see core/cli/registry.h); this file only parses, dispatches and turns errors into exit codes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "core/cli/registry.h"
#include "core/error.h"
#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "globalswarm: steering robot swarms with one global input.\n"
      "Simulates, renders, fits and drives the tasks of Shahrokhi & Becker (CASE 2016)."};
  app.name("globalswarm");
  app.set_version_flag("--version", std::string("globalswarm ") + gs::kVersion);
  app.require_subcommand(1);
  gs::cli::add_registered_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the usage error
    return code == 0 ? 0 : 2;      // every usage error exits 2, like every input error
  } catch (const gs::Error& e) {
    std::fprintf(stderr, "globalswarm: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "globalswarm: error: %s\n", e.what());
    return 2;
  }
  return gs::cli::exit_code();
}
