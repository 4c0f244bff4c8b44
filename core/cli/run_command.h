// SPDX-License-Identifier: MIT
// Extension point of `globalswarm run` for modules above core.
//
// Why it exists: `run --frames` draws frames while the simulation runs, but core must not depend
// on render. A module registers a RunExtension (from a static initializer in its gs_<module>_cli
// OBJECT library); core's run command lets it add options and, for each run, an observer.
#pragma once

#include <memory>
#include <string>

#include "core/run.h"

namespace CLI {
class App;
}

namespace gs::cli {

struct RunExtension {
  /// Adds the extension's options to the `run` subcommand.
  void (*add_options)(CLI::App& run_command) = nullptr;
  /// Lets the extension adjust the scenario before the run (e.g. the robots.csv stride).
  void (*prepare)(Scenario& scenario) = nullptr;
  /// An observer for this run, or nullptr when the extension's options were not given.
  std::unique_ptr<RunObserver> (*make_observer)(const Scenario& scenario, const std::string& out_dir) = nullptr;
};

void register_run_extension(const RunExtension& extension);

}  // namespace gs::cli
