// SPDX-License-Identifier: MIT
#include "tests/golden_state.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"

#ifndef GS_GOLDEN_DIR
#error "GS_GOLDEN_DIR must be defined by the build"
#endif

namespace gs::tests {

void Fnv1a64::add_u64(std::uint64_t bits) {
  for (int i = 0; i < 8; ++i) {
    h_ ^= (bits >> (8 * i)) & 0xffu;
    h_ *= 1099511628211ull;
  }
}
void Fnv1a64::add(double x) { add_u64(std::bit_cast<std::uint64_t>(x)); }
void Fnv1a64::add(std::int64_t x) { add_u64(static_cast<std::uint64_t>(x)); }

std::string state_key(const std::string& scenario, long step) { return fmt::format("{}@{}", scenario, step); }

StateRecord state_record(const std::string& scenario, const gs::World& world) {
  StateRecord r;
  r.scenario = scenario;
  r.step = world.step_index();
  Fnv1a64 h;
  h.add(static_cast<std::int64_t>(r.step));
  for (const auto& p : world.robot_positions()) {
    h.add(p.x);
    h.add(p.y);
  }
  const auto& m = world.measurement();
  h.add(m.object.x_m);
  h.add(m.object.y_m);
  h.add(m.object.theta_rad);
  r.fnv1a64 = h.value();
  r.object_x_m = m.object.x_m;
  r.object_y_m = m.object.y_m;
  r.object_theta_rad = m.object.theta_rad;
  r.mean_x_m = m.swarm.mean_m.x;
  r.mean_y_m = m.swarm.mean_m.y;
  r.n_contact = world.n_contact();
  return r;
}

namespace {

// A TOML float in shortest round-trip form ("2" would read back as an integer).
std::string toml_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

[[noreturn]] void bad(const std::string& path, const toml::node& n, const std::string& field, const std::string& msg) {
  input_error(path, static_cast<int>(n.source().begin.line), field, msg);
}

double get_double(const std::string& path, const toml::table& t, const char* key) {
  const toml::node* n = t.get(key);
  if (!n) bad(path, t, key, "missing");
  if (auto v = n->value<double>()) return *v;
  bad(path, *n, key, "expected a number");
}

}  // namespace

std::map<std::string, StateRecord> read_state_file(const std::string& path) {
  std::map<std::string, StateRecord> out;
  if (!std::filesystem::exists(path)) return out;
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    input_error(path, static_cast<int>(e.source().begin.line), "", std::string(e.description()));
  }
  const toml::table* states = doc["states"].as_table();
  if (!states) {
    if (doc.empty()) return out;
    input_error(path, 1, "states", "missing table [states]");
  }
  for (const auto& [key, node] : *states) {
    const toml::table* t = node.as_table();
    if (!t) bad(path, node, std::string(key.str()), "expected a table");
    StateRecord r;
    const auto scenario = (*t)["scenario"].value<std::string>();
    const auto step = (*t)["step"].value<std::int64_t>();
    const auto hash = (*t)["fnv1a64"].value<std::string>();
    const auto n_contact = (*t)["n_contact"].value<std::int64_t>();
    if (!scenario) bad(path, *t, "scenario", "missing or not a string");
    if (!step || *step < 0) bad(path, *t, "step", "missing or not a non-negative integer");
    if (!hash || hash->size() != 16 || hash->find_first_not_of("0123456789abcdef") != std::string::npos)
      bad(path, *t, "fnv1a64", "expected 16 lower-case hex digits");
    if (!n_contact) bad(path, *t, "n_contact", "missing or not an integer");
    r.scenario = *scenario;
    r.step = static_cast<long>(*step);
    r.fnv1a64 = std::stoull(*hash, nullptr, 16);
    r.object_x_m = get_double(path, *t, "object_x_m");
    r.object_y_m = get_double(path, *t, "object_y_m");
    r.object_theta_rad = get_double(path, *t, "object_theta_rad");
    r.mean_x_m = get_double(path, *t, "mean_x_m");
    r.mean_y_m = get_double(path, *t, "mean_y_m");
    r.n_contact = static_cast<long>(*n_contact);
    if (state_key(r.scenario, r.step) != std::string(key.str()))
      bad(path, *t, std::string(key.str()), "key does not match scenario@step");
    out.emplace(std::string(key.str()), r);
  }
  return out;
}

void write_state_file(const std::string& path, const std::map<std::string, StateRecord>& entries) {
  std::string s =
      "# Simulation goldens (tests/golden_state.h): FNV-1a 64 of the bit patterns of the step, every\n"
      "# robot's (x_m, y_m) and the object's (x_m, y_m, theta_rad) at fixed steps, plus readable values.\n"
      "# Rewritten by GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden; never edit the hashes by hand.\n";
  for (const auto& [key, r] : entries) {
    s += fmt::format("\n[states.\"{}\"]\nscenario = \"{}\"\nstep = {}\nfnv1a64 = \"{:016x}\"\n", key, r.scenario,
                     r.step, r.fnv1a64);
    s += fmt::format("object_x_m = {}\nobject_y_m = {}\nobject_theta_rad = {}\n", toml_double(r.object_x_m),
                     toml_double(r.object_y_m), toml_double(r.object_theta_rad));
    s += fmt::format("mean_x_m = {}\nmean_y_m = {}\nn_contact = {}\n", toml_double(r.mean_x_m), toml_double(r.mean_y_m),
                     r.n_contact);
  }
  const std::filesystem::path p(path);
  if (p.has_parent_path()) make_dirs(p.parent_path().string());
  write_file_atomic(path, s);
}

namespace {

// Holds an flock(2) on a lock file while alive (parallel ctest processes update one file).
class FileLock {
 public:
  explicit FileLock(const std::string& path) {
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(fmt::format("cannot open lock file {}", path));
    if (::flock(fd_, LOCK_EX) != 0) {
      ::close(fd_);
      throw Error(fmt::format("cannot lock {}", path));
    }
  }
  ~FileLock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

bool same(const StateRecord& a, const StateRecord& b) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  return a.fnv1a64 == b.fnv1a64 && a.n_contact == b.n_contact && bits(a.object_x_m) == bits(b.object_x_m) &&
         bits(a.object_y_m) == bits(b.object_y_m) && bits(a.object_theta_rad) == bits(b.object_theta_rad) &&
         bits(a.mean_x_m) == bits(b.mean_x_m) && bits(a.mean_y_m) == bits(b.mean_y_m);
}

}  // namespace

StateCheck check_states(const std::string& path, const std::vector<StateRecord>& actual, bool update) {
  StateCheck c;
  if (update) {
    const std::filesystem::path p(path);
    if (p.has_parent_path()) make_dirs(p.parent_path().string());
    FileLock lock(path + ".lock");
    auto entries = read_state_file(path);
    for (const auto& r : actual) {
      auto& e = entries[state_key(r.scenario, r.step)];
      if (!same(e, r) || e.scenario != r.scenario) c.updated = true;
      e = r;
    }
    if (c.updated) write_state_file(path, entries);
    c.passed = true;
    c.message = c.updated ? "updated " + path : "unchanged " + path;
    return c;
  }
  const auto entries = read_state_file(path);
  std::ostringstream msg;
  int failures = 0;
  for (const auto& r : actual) {
    const std::string key = state_key(r.scenario, r.step);
    const auto it = entries.find(key);
    if (it == entries.end()) {
      ++failures;
      msg << fmt::format("{}: no entry [states.\"{}\"]; to create it run GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden\n",
                         path, key);
      continue;
    }
    const StateRecord& e = it->second;
    if (e.fnv1a64 == r.fnv1a64 && same(e, r)) continue;
    ++failures;
    const double dpos = std::hypot(r.object_x_m - e.object_x_m, r.object_y_m - e.object_y_m);
    const double dmean = std::hypot(r.mean_x_m - e.mean_x_m, r.mean_y_m - e.mean_y_m);
    msg << fmt::format(
        "{} ({}): state changed: fnv1a64 {:016x}, expected {:016x}\n"
        "  object moved {:.3g} m (now ({}, {}), expected ({}, {})), turned {:.3g} rad (now {}, expected {})\n"
        "  swarm mean moved {:.3g} m (now ({}, {}), expected ({}, {})); n_contact {} (expected {})\n",
        key, path, r.fnv1a64, e.fnv1a64, dpos, r.object_x_m, r.object_y_m, e.object_x_m, e.object_y_m,
        r.object_theta_rad - e.object_theta_rad, r.object_theta_rad, e.object_theta_rad, dmean, r.mean_x_m, r.mean_y_m,
        e.mean_x_m, e.mean_y_m, r.n_contact, e.n_contact);
    if (dpos < 1e-9 && dmean < 1e-9 && std::abs(r.object_theta_rad - e.object_theta_rad) < 1e-9)
      msg << "  (differences below 1e-9: a different binary or libm? tests/trajectory_golden_test compares "
             "with tolerances)\n";
  }
  if (failures > 0) {
    msg << "If the change is intended: GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden, review, commit.\n";
    c.message = msg.str();
    c.passed = false;
  } else {
    c.passed = true;
  }
  return c;
}

bool update_golden_requested() {
  const char* v = std::getenv("GLOBALSWARM_UPDATE_GOLDEN");
  const bool requested = v != nullptr && std::string(v) == "1";
  const char* ci = std::getenv("CI");
  const bool under_ci = ci && *ci && std::string(ci) != "0" && std::string(ci) != "false";
  if (requested && under_ci)
    throw Error("GLOBALSWARM_UPDATE_GOLDEN=1 while CI is set: CI never updates the baselines in tests/golden");
  return requested;
}

std::string golden_dir() { return GS_GOLDEN_DIR; }

}  // namespace gs::tests
