// SPDX-License-Identifier: MIT
// Internal to golden.cpp: the failure outputs under golden-out/ and the flock(2) helper.
#pragma once

#include <string>

#include "render/image/golden.h"

namespace gs::render {

/// An exclusive flock(2) on `path` (created if missing), held for the object's lifetime. Works across
/// processes (ctest -j runs tests in parallel processes); blocks until the lock is free.
class FileLock {
 public:
  explicit FileLock(const std::string& path);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

/// Where one golden image's failure outputs go: <out>/<suite>/<name>.{actual,expected,diff}.png etc.
struct GoldenOutputs {
  std::string out_dir, dir, actual, expected, diff, record, index;
};
GoldenOutputs golden_outputs(const std::string& out_dir, const std::string& suite, const std::string& name);

/// Writes the actual (and, when given, expected and diff) PNGs and the .result.json record, rebuilds
/// index.html, and fills r's paths. r.metrics must be set.
void record_golden_failure(const GoldenOutputs& out, const std::string& key, const Image& actual, const Image* expected,
                           GoldenResult& r);
/// Removes that image's failure outputs (if any) and rebuilds index.html.
void clear_golden_failure(const GoldenOutputs& out);

}  // namespace gs::render
