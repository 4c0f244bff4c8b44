// SPDX-License-Identifier: MIT
#include "render/image/golden.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fmt/core.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image/golden_report.h"

#ifndef GS_GOLDEN_DIR
#define GS_GOLDEN_DIR "tests/golden"
#endif
#ifndef GS_GOLDEN_OUT_DEFAULT
#define GS_GOLDEN_OUT_DEFAULT "build/golden-out"
#endif

namespace fs = std::filesystem;

namespace gs::render {

constexpr int kBaselineZlibLevel = 9;  // baselines live in git: smallest files
const char* const kUpdateHint =
    "to create or accept it: GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden (or make golden-update), then "
    "review and commit the PNG and tests/golden/manifest.toml";

namespace {

// CI's environment has CI set (CI=true); "", "0" and "false" count as unset.
bool under_ci() {
  const char* ci = std::getenv("CI");
  return ci && *ci && std::string(ci) != "0" && std::string(ci) != "false";
}

void check_name(const std::string& what, const std::string& s, bool may_be_empty) {
  bool ok = may_be_empty || !s.empty();
  for (char c : s) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!ok || s == "." || s == "..")
    throw Error(fmt::format("golden: {} '{}' must be non-empty and use only [A-Za-z0-9_.-]", what, s));
}

Image to_rgb(const Image& in) {
  if (in.channels == 3) return in;
  Image out{in.width, in.height, 3, {}};
  out.pixels.resize(static_cast<std::size_t>(in.width) * in.height * 3);
  for (std::size_t i = 0, j = 0; j < out.pixels.size(); i += 4, j += 3)
    out.pixels[j] = in.pixels[i], out.pixels[j + 1] = in.pixels[i + 1], out.pixels[j + 2] = in.pixels[i + 2];
  return out;
}

GoldenResult update(const std::string& key, const std::string& name, const Image& actual, const GoldenOptions& o,
                    const std::string& golden_dir, const std::string& baseline) {
  GoldenResult r;
  r.passed = true;
  r.baseline_path = baseline;
  const std::string manifest = golden_dir + "/manifest.toml";
  make_dirs(golden_dir);
  FileLock lock(golden_dir + "/.manifest.lock");  // read-modify-write of the manifest across processes
  make_dirs(fs::path(baseline).parent_path().string());
  auto entries = read_golden_manifest(manifest);
  const std::string sha = pixel_sha256(actual);
  bool same_pixels = false;
  if (fs::exists(baseline)) {
    try {
      same_pixels = pixel_sha256(read_png(baseline)) == sha;
    } catch (const Error&) {
      same_pixels = false;  // a corrupt baseline is simply replaced
    }
  }
  if (!same_pixels) write_png(baseline, to_rgb(actual), kBaselineZlibLevel);

  const auto old = entries.find(key);
  GoldenEntry e = old != entries.end() ? old->second : GoldenEntry{};
  e.suite = o.suite;
  e.name = name;
  if (!o.command.empty() || old == entries.end()) e.command = o.command;
  if (!o.renderer.empty() || old == entries.end()) e.renderer = o.renderer;
  if (o.tolerance) e.tolerance = *o.tolerance;
  e.width = actual.width;
  e.height = actual.height;
  e.sha256 = sha;
  const bool entry_changed = old == entries.end() || old->second.command != e.command ||
                             old->second.renderer != e.renderer || old->second.sha256 != e.sha256 ||
                             old->second.width != e.width || old->second.height != e.height ||
                             old->second.tolerance.max_delta != e.tolerance.max_delta ||
                             old->second.tolerance.max_fraction != e.tolerance.max_fraction;
  if (entry_changed) {
    entries[key] = e;
    write_golden_manifest(manifest, entries);
  }
  r.updated = entry_changed || !same_pixels;
  r.message = fmt::format("golden '{}': {} ({}x{}, sha256 {}){}", key,
                          r.updated ? "baseline updated" : "baseline already up to date", e.width, e.height,
                          sha.substr(0, 16), same_pixels ? "" : "; wrote " + baseline);
  return r;
}

}  // namespace

GoldenResult check_golden(const std::string& name, const Image& actual, const GoldenOptions& o) {
  check_name("name", name, false);
  check_name("suite", o.suite, true);
  const std::string golden_dir = o.golden_dir.empty() ? std::string(GS_GOLDEN_DIR) : o.golden_dir;
  std::string out_dir = o.out_dir;
  if (out_dir.empty()) {
    const char* env = std::getenv("GLOBALSWARM_GOLDEN_OUT");
    out_dir = env && *env ? env : GS_GOLDEN_OUT_DEFAULT;
  }
  const char* env_update = std::getenv("GLOBALSWARM_UPDATE_GOLDEN");
  const bool do_update = o.update.value_or(env_update && std::string(env_update) == "1");
  // CI never rewrites the committed baselines: asked for by the environment there, it is an error
  // (the test fails) rather than a silent pass.
  if (do_update && !o.update && o.golden_dir.empty() && under_ci())
    throw Error(
        fmt::format("golden '{}': GLOBALSWARM_UPDATE_GOLDEN=1 while CI is set: CI never updates the baselines in {}",
                    golden_key(o.suite, name), golden_dir));
  const std::string key = golden_key(o.suite, name);
  const std::string baseline = (fs::path(golden_dir) / o.suite / (name + ".png")).string();
  const GoldenOutputs out = golden_outputs(out_dir, o.suite, name);

  GoldenResult r;
  if (do_update) {
    r = update(key, name, actual, o, golden_dir, baseline);
    clear_golden_failure(out);
    return r;
  }
  r.baseline_path = baseline;

  // Everything that can go wrong before a comparison becomes a failure with instructions.
  std::string problem;
  Image expected;
  const auto entries = read_golden_manifest(golden_dir + "/manifest.toml");
  const auto it = entries.find(key);
  if (!fs::exists(baseline)) {
    problem = fmt::format("no baseline {}", baseline);
  } else if (it == entries.end()) {
    problem = fmt::format("baseline {} has no entry [images.\"{}\"] in {}/manifest.toml", baseline, key, golden_dir);
  } else {
    try {
      expected = read_png(baseline);
    } catch (const Error& e) {
      problem = fmt::format("unreadable baseline: {}", e.what());
    }
    if (problem.empty() && (expected.width != it->second.width || expected.height != it->second.height ||
                            pixel_sha256(expected) != it->second.sha256))
      problem = fmt::format("manifest entry \"{}\" ({}x{}, sha256 {}) does not match the baseline {} ({}x{})", key,
                            it->second.width, it->second.height, it->second.sha256.substr(0, 16), baseline,
                            expected.width, expected.height);
  }
  if (!problem.empty()) {
    r.metrics.message = problem;
    record_golden_failure(out, key, actual, nullptr, r);
    r.message = fmt::format("golden '{}' FAILED: {}\n  actual:   {}\n  index:    {}\n  {}", key, problem, r.actual_path,
                            r.index_path, kUpdateHint);
    return r;
  }

  const GoldenEntry& entry = it->second;
  if (pixel_sha256(actual) == entry.sha256) {
    r.passed = true;
    r.metrics = compare(actual, expected, entry.tolerance);  // cheap; fills the metrics (all zero)
    r.message = fmt::format("golden '{}': identical to {}", key, baseline);
    clear_golden_failure(out);
    return r;
  }
  r.metrics = compare(actual, expected, entry.tolerance);
  r.passed = r.metrics.passed;
  std::string renderer_note;
  if (!o.renderer.empty() && o.renderer != entry.renderer)
    renderer_note = fmt::format("\n  note: baseline renderer '{}', this run '{}'", entry.renderer, o.renderer);
  if (r.passed) {
    clear_golden_failure(out);
    r.message = fmt::format("golden '{}' passed: {}{}", key, r.metrics.message, renderer_note);
    return r;
  }
  record_golden_failure(out, key, actual, &expected, r);
  r.message = fmt::format(
      "golden '{}' FAILED against {}\n  {}{}\n  actual:   {}\n  expected: {}\n  diff:     {}\n  index:    {}\n  {}",
      key, baseline, r.metrics.message, renderer_note, r.actual_path, r.expected_path, r.diff_path, r.index_path,
      kUpdateHint);
  return r;
}

}  // namespace gs::render
