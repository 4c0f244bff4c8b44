// SPDX-License-Identifier: MIT
// Golden-image checks for tests: compare an image against a committed baseline, explain a failure
// with files a person can look at, and rewrite baselines on request.
//
// Layout (GoldenOptions::golden_dir, default <source>/tests/golden):
//   <golden_dir>/<suite>/<name>.png   the baseline (RGB, zlib level 9; alpha is never stored)
//   <golden_dir>/manifest.toml        one [images."<suite>/<name>"] table per baseline: suite, name,
//                                     command, width, height, sha256 (= pixel_sha256 of the decoded
//                                     baseline), max_delta, max_fraction, renderer
// On failure, under GoldenOptions::out_dir (default $GLOBALSWARM_GOLDEN_OUT, else <build>/golden-out):
//   <out>/<suite>/<name>.actual.png, .expected.png, .diff.png, .result.json, and <out>/index.html
//   (all current failures side by side with their metrics; rebuilt from the .result.json files, so
//   tests in parallel processes each add their own). A later pass removes that name's files.
//
// Check, in order: a missing baseline or manifest entry fails with instructions; a manifest entry that
// does not match its baseline (size or sha256) fails; then tier 1 (pixel_sha256 equal -> pass) and
// tier 2 (compare() with the entry's max_delta / max_fraction; see compare.h).
//
// Update (GLOBALSWARM_UPDATE_GOLDEN=1, or GoldenOptions::update): under an flock(2) on
// <golden_dir>/.manifest.lock, the baseline PNG is rewritten if its pixels changed and the manifest
// entry is rewritten atomically, other entries preserved. CI never sets the variable; should it be
// set while CI is (CI=true, as in CI's environment), an update of the default baselines throws.
//
//   gs::render::GoldenOptions o;
//   o.suite = "frames"; o.command = "globalswarm render ..."; o.renderer = gl_renderer_and_version;
//   auto r = gs::render::check_golden("start", frame, o);
//   EXPECT_TRUE(r.passed) << r.message;
// Register such tests with LABELS golden so that `ctest -L golden` finds them.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "render/image/compare.h"
#include "render/image/image.h"

namespace gs::render {

struct GoldenOptions {
  std::string suite;                        ///< subdirectory of golden_dir: "frames", "sheets", "plots"; [A-Za-z0-9_.-]
  std::string command;                      ///< what makes the image (recorded in the manifest on update)
  std::string renderer;                     ///< GL_RENDERER + " / " + GL_VERSION, or "cairo" (recorded on update)
  std::optional<CompareOptions> tolerance;  ///< written on update; unset keeps the entry's (or defaults)
  std::string golden_dir;                   ///< empty: <source>/tests/golden
  std::string out_dir;                      ///< empty: $GLOBALSWARM_GOLDEN_OUT, else <build>/golden-out
  std::optional<bool> update;               ///< unset: true iff GLOBALSWARM_UPDATE_GOLDEN=1
};

struct GoldenResult {
  bool passed = false;
  bool updated = false;   ///< update mode changed the baseline or its manifest entry
  std::string message;    ///< verdict, metrics and the paths of the written files
  CompareResult metrics;  ///< filled when a comparison ran
  std::string baseline_path, actual_path, expected_path, diff_path, index_path;  ///< failure outputs
};

/// Checks `actual` against the baseline <suite>/<name> (or rewrites it in update mode). Never throws
/// for a failed comparison; throws gs::Error for a bad name, an unreadable manifest or an I/O error.
GoldenResult check_golden(const std::string& name, const Image& actual, const GoldenOptions& options = {});

/// One manifest table.
struct GoldenEntry {
  std::string suite, name, command, renderer, sha256;
  int width = 0, height = 0;
  CompareOptions tolerance;
};

/// Reads a manifest (a missing file is an empty manifest); keys are "<suite>/<name>" (or "<name>").
/// Throws gs::Error "FILE:LINE: field 'F': ..." on a malformed one.
std::map<std::string, GoldenEntry> read_golden_manifest(const std::string& path);
/// Writes the whole manifest atomically, entries sorted by key.
void write_golden_manifest(const std::string& path, const std::map<std::string, GoldenEntry>& entries);
/// The manifest key of an entry.
std::string golden_key(const std::string& suite, const std::string& name);

}  // namespace gs::render
