// SPDX-License-Identifier: MIT
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {

Scratch& Scratch::get() {
  static Scratch s;  // one per process, removed at exit
  return s;
}

Scratch::Scratch() {
  std::error_code ec;
  const std::string base = std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : "/tmp";
  std::string tmpl = base + "/gs-fuzz-XXXXXX";
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("fuzz: cannot make a scratch folder in " + base);
  dir_ = tmpl;
  static std::string to_remove;
  to_remove = dir_;
  std::atexit([] {
    std::error_code e;
    std::filesystem::remove_all(to_remove, e);
  });
}

std::string Scratch::write(const std::string& name, std::string_view bytes) const {
  const std::string path = file(name);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("fuzz: cannot write " + path);
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("fuzz: cannot write " + path);
  return path;
}

void Scratch::remove(const std::string& name) const { std::remove(file(name).c_str()); }

}  // namespace gs::fuzz
