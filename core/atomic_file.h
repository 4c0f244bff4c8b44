// SPDX-License-Identifier: MIT
// Atomic output files: nothing is ever left half-written under its final name.
//
// AtomicFile writes to "<path>.tmp.<pid>" in the same directory and renames it over <path> on
// commit() (rename(2) is atomic within a file system). If the object is destroyed without
// commit(), for example because an exception unwound the stack, the temporary file is removed.
// A process killed with SIGKILL may leave a "*.tmp.*" file behind, never a truncated <path>.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace gs {

class AtomicFile {
 public:
  /// Opens the temporary file. Throws gs::Error if the directory is not writable.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stdio stream to write to (fully buffered, 1 MiB).
  std::FILE* stream() { return f_; }
  void write(std::string_view s);
  /// Flushes, fsyncs and renames onto the final path. Throws gs::Error on an I/O error.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
};

/// Writes `content` to `path` atomically.
void write_file_atomic(const std::string& path, std::string_view content);

/// Reads a whole file. Throws gs::Error naming the file when it cannot be read.
std::string read_file(const std::string& path);

/// Creates a directory and its parents. Throws gs::Error on failure.
void make_dirs(const std::string& path);

}  // namespace gs
