// SPDX-License-Identifier: MIT
// The command registry of the `globalswarm` binary.
//
// Why it exists: the binary's commands come from several modules (core, render, fit, hardware,
// reports), and dependencies must point one way (modules depend on core, never the reverse).
// So core's main() does not know the commands; each module registers its own from a static
// GS_REGISTER_COMMAND in an OBJECT library (gs_<module>_cli) that the binary links whole.
//
// A command's setup function adds one subcommand to the CLI11 app and gives it a callback. The
// callback reports its exit status with set_exit_code() (0 when not called); failures are thrown
// as gs::Error and become "globalswarm: error: ..." with exit code 2.
//
//   static void setup_hello(CLI::App& app) {
//     auto* cmd = app.add_subcommand("hello", "Say hello");
//     cmd->callback([] { std::puts("hello"); });
//   }
//   GS_REGISTER_COMMAND(hello, 50, setup_hello);
#pragma once

namespace CLI {
class App;
}

namespace gs::cli {

using SetupFn = void (*)(CLI::App& app);

/// Registers a command; `order` sorts the --help listing (lower first).
void register_command(const char* name, int order, SetupFn setup);
/// Adds every registered command to `app`, in order.
void add_registered_commands(CLI::App& app);
/// Sets the process exit code returned by main() after the command's callback.
void set_exit_code(int code);
int exit_code();

struct Registrar {
  Registrar(const char* name, int order, SetupFn setup) { register_command(name, order, setup); }
};

}  // namespace gs::cli

#define GS_REGISTER_COMMAND(name, order, setup) static ::gs::cli::Registrar gs_registrar_##name(#name, order, setup)
