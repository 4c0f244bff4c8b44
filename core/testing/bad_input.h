// SPDX-License-Identifier: MIT
// The harness of the bad-input catalogues: one table row per malformed input, the
// input written to a file, the real loader run on it, and the message checked.
//
// Why it exists: the catalogues of scenarios, sweeps, figures, recordings, calibrations and PNGs
// differ only in their rows and in which loader they call; the temporary files, the garbage,
// the sparse 1 GB files and the check of the message are the same, and live here once.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace gs::test {

/// One malformed input. `expected`: substrings the message must hold, in any order; a leading
/// "@" stands for the input file's path ("@:3:" = "PATH:3:"). `file`: which file of a
/// multi-file input (a recording folder) the text replaces; empty for single-file inputs.
struct BadInput {
  std::string name;
  std::string file;
  std::string text;
  std::vector<std::string> expected;

  BadInput(std::string name, std::string text, std::vector<std::string> expected);
  BadInput(std::string name, std::string file, std::string text, std::vector<std::string> expected);
};

/// A fresh-per-process directory for one catalogue, "<gtest temp dir>/gs_<tag>_<pid>", created.
std::string temp_dir(const std::string& tag);

/// Writes `bytes` to `path` exactly (binary); returns `path`.
std::string put(const std::string& path, const std::string& bytes);

/// Writes a file of `size` bytes: `head`, then a hole (NUL bytes that take no disk space).
/// `tail` is written at the end (the last tail.size() bytes), after the hole.
std::string put_sparse(const std::string& path, const std::string& head, long long size, const std::string& tail = "");

/// `n` random bytes from `seed` (std::mt19937). Without `nul_at` every NUL byte is replaced by
/// 0xfe, so the garbage holds none; with it, byte `nul_at` is set to NUL (and others may be).
std::string garbage(std::size_t n, unsigned seed, std::size_t nul_at = std::string::npos);

/// Runs `load`, which must throw gs::Error holding every `expected` substring ("@" = `path`),
/// within `max_seconds` (bad input must never make a reader hang). Failures are reported as
/// gtest failures naming `name`.
void expect_refused(const std::function<void()>& load, const std::string& path,
                    const std::vector<std::string>& expected, const std::string& name, double max_seconds = 5.0);

/// The catalogue's "1 GB line": writes a sparse 1 GB file at `path` starting with `head`, expects
/// `load` to refuse it quickly with `expected` (a reader must refuse it from its size, not read
/// it), then removes it.
void expect_1gb_file_refused(const std::string& path, const std::string& head,
                             const std::function<void(const std::string&)>& load,
                             const std::vector<std::string>& expected);

/// For each case: writes its text to "<dir>/<name><ext>" and expects `load(path)` to refuse it.
void expect_all_refused(const std::vector<BadInput>& cases, const std::string& dir, const std::string& ext,
                        const std::function<void(const std::string&)>& load, double max_seconds = 5.0);

}  // namespace gs::test
