// SPDX-License-Identifier: MIT
// `globalswarm run` and `globalswarm scenarios`.
#include "core/cli/run_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <vector>

#include "core/calibration.h"
#include "core/cli/registry.h"
#include "core/error.h"
#include "core/recording.h"
#include "core/run.h"

namespace gs::cli {
namespace {

std::vector<RunExtension>& extensions() {
  static std::vector<RunExtension> e;
  return e;
}

struct RunArgs {
  std::string scenario, out;
  std::vector<std::string> sets;
  long long seed = -1;
  double duration_s = -1;
  int every = 0, robots_every = 0;
  bool quiet = false;
  std::string calibration;
  RecordOptions record;
  long long record_seed = -1;
};

void setup_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Simulate a scenario and write its trajectory, robots, scenario and summary");
  cmd->add_option("scenario", args->scenario, "A built-in scenario name (see `globalswarm scenarios`) or a TOML path")
      ->required();
  cmd->add_option("--out", args->out, "Output directory (created)")->required();
  cmd->add_option("--seed", args->seed, "Random seed (overrides run.seed)");
  cmd->add_option("--duration", args->duration_s, "Simulated seconds (overrides run.duration_s)");
  cmd->add_option("--set", args->sets, "Override a field: KEY=VALUE, e.g. controller.torque.C=1.0 (repeatable)");
  cmd->add_option("--every", args->every, "Write a trajectory row every N steps (overrides run.log_every)");
  cmd->add_option("--robots-every", args->robots_every, "Write robot positions every N steps (run.robots_every)");
  cmd->add_flag("--quiet", args->quiet, "No progress line");
  cmd->add_option("--calibration", args->calibration,
                  "Load a calibration.toml (globalswarm fit) into kilobot.speed_mps, kilobot.response_time_s and "
                  "physics.object_ground_friction");
  cmd->add_option("--record", args->record.dir,
                  "Also write the run as a recording (robots.csv, lights.csv, object.csv, rig.toml; lights mode)");
  cmd->add_option("--record-hz", args->record.camera_hz, "Recording camera rate, frames per second (default 10)");
  cmd->add_option("--record-noise", args->record.noise_m, "Recording tracking noise sd per axis, m (default 0)");
  cmd->add_option("--record-dropout", args->record.dropout, "Probability a robot is missing from a frame (0)");
  cmd->add_option("--record-outliers", args->record.outliers, "Probability a detection is a random point (0)");
  cmd->add_option("--record-object-noise", args->record.object_noise_m, "Object tracking noise sd, m (0)");
  cmd->add_option("--record-seed", args->record_seed, "Seed of the recording's imperfections (default: run seed)");
  for (const auto& e : extensions())
    if (e.add_options) e.add_options(*cmd);
  cmd->callback([args] {
    std::vector<std::string> sets = args->sets;
    if (args->seed >= 0) sets.push_back(fmt::format("run.seed={}", args->seed));
    if (args->duration_s >= 0) sets.push_back(fmt::format("run.duration_s={}", args->duration_s));
    if (args->every > 0) sets.push_back(fmt::format("run.log_every={}", args->every));
    if (args->robots_every > 0) sets.push_back(fmt::format("run.robots_every={}", args->robots_every));
    Scenario s = load_scenario(args->scenario, sets);
    if (!args->calibration.empty()) {
      std::string log = apply_calibration(read_calibration(args->calibration), args->calibration, s);
      if (!args->quiet) fmt::print("calibration {}:\n{}", args->calibration, log);
    }
    for (const auto& e : extensions())
      if (e.prepare) e.prepare(s);
    std::vector<std::unique_ptr<RunObserver>> owned;
    RunOptions opt;
    opt.out_dir = args->out;
    opt.quiet = args->quiet;
    for (const auto& e : extensions())
      if (e.make_observer)
        if (auto o = e.make_observer(s, args->out)) {
          opt.observers.push_back(o.get());
          owned.push_back(std::move(o));
        }
    if (!args->record.dir.empty()) {
      RecordOptions ro = args->record;
      ro.seed = args->record_seed >= 0 ? static_cast<unsigned long long>(args->record_seed) : s.run.seed;
      auto rec = make_recorder(s, ro);
      opt.observers.push_back(rec.get());
      owned.push_back(std::move(rec));
    }
    RunResult r = run_scenario(s, opt);
    if (!args->quiet)
      fmt::print("{}: {} steps, {:.1f} s simulated in {:.2f} s ({:.0f}x real time) -> {}\n", s.name,
                 r.summary["steps"].get<long>(), r.summary["simulated_s"].get<double>(),
                 r.summary["wall_s"].get<double>(), r.summary["real_time_factor"].get<double>(), args->out);
  });
}

void setup_scenarios(CLI::App& app) {
  auto show = std::make_shared<std::string>();
  auto names = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("scenarios", "List the built-in scenarios, one per task of the paper");
  cmd->add_option("--show", *show, "Print the TOML of one built-in scenario, fully resolved");
  cmd->add_flag("--names", *names, "Print only the names");
  cmd->callback([show, names] {
    if (!show->empty()) {
      fmt::print("{}", to_toml(load_scenario(*show)));
      return;
    }
    for (const auto& b : builtin_scenarios())
      if (*names) fmt::print("{}\n", b.name);
      else fmt::print("{:<12} {}\n", b.name, b.summary);
  });
}

}  // namespace

void register_run_extension(const RunExtension& e) { extensions().push_back(e); }

}  // namespace gs::cli

GS_REGISTER_COMMAND(run, 10, gs::cli::setup_run);
GS_REGISTER_COMMAND(scenarios, 11, gs::cli::setup_scenarios);
