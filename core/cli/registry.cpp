// SPDX-License-Identifier: MIT
#include "core/cli/registry.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

namespace gs::cli {
namespace {
struct Entry {
  std::string name;
  int order;
  SetupFn setup;
};
std::vector<Entry>& entries() {
  static std::vector<Entry> e;  // function-local: safe during static initialisation
  return e;
}
int g_exit_code = 0;
}  // namespace

void register_command(const char* name, int order, SetupFn setup) { entries().push_back({name, order, setup}); }

void add_registered_commands(CLI::App& app) {
  auto e = entries();
  std::stable_sort(e.begin(), e.end(), [](const Entry& a, const Entry& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  for (const auto& x : e) x.setup(app);
}

void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }

}  // namespace gs::cli
