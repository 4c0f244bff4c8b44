// SPDX-License-Identifier: MIT
#include "core/testing/bad_input.h"

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"

namespace gs::test {

BadInput::BadInput(std::string name_, std::string text_, std::vector<std::string> expected_)
    : name(std::move(name_)), text(std::move(text_)), expected(std::move(expected_)) {}

BadInput::BadInput(std::string name_, std::string file_, std::string text_, std::vector<std::string> expected_)
    : name(std::move(name_)), file(std::move(file_)), text(std::move(text_)), expected(std::move(expected_)) {}

std::string temp_dir(const std::string& tag) {
  const auto d = std::filesystem::path(::testing::TempDir()) / ("gs_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

std::string put(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

std::string put_sparse(const std::string& path, const std::string& head, long long size, const std::string& tail) {
  const int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
  EXPECT_GE(fd, 0) << path;
  if (fd < 0) return path;
  EXPECT_EQ(::write(fd, head.data(), head.size()), ssize_t(head.size())) << path;
  if (!tail.empty()) {
    EXPECT_EQ(::lseek(fd, off_t(size) - off_t(tail.size()), SEEK_SET), off_t(size) - off_t(tail.size())) << path;
    EXPECT_EQ(::write(fd, tail.data(), tail.size()), ssize_t(tail.size())) << path;
  }
  EXPECT_EQ(::ftruncate(fd, off_t(size)), 0) << path;
  ::close(fd);
  return path;
}

std::string garbage(std::size_t n, unsigned seed, std::size_t nul_at) {
  std::mt19937 g(seed);
  std::string s(n, ' ');
  for (auto& c : s) {
    c = char(g() & 0xff);
    if (nul_at == std::string::npos && c == 0) c = char(0xfe);
  }
  if (nul_at < n) s[nul_at] = '\0';
  return s;
}

void expect_refused(const std::function<void()>& load, const std::string& path,
                    const std::vector<std::string>& expected, const std::string& name, double max_seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    load();
    ADD_FAILURE() << name << ": accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (std::string f : expected) {
      if (f.rfind("@", 0) == 0) f = path + f.substr(1);
      EXPECT_NE(what.find(f), std::string::npos) << name << ": '" << f << "' not in: " << what;
    }
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), max_seconds) << name;
}

void expect_1gb_file_refused(const std::string& path, const std::string& head,
                             const std::function<void(const std::string&)>& load,
                             const std::vector<std::string>& expected) {
  put_sparse(path, head, 1LL << 30);
  expect_refused([&] { load(path); }, path, expected, path);
  std::filesystem::remove(path);
}

void expect_all_refused(const std::vector<BadInput>& cases, const std::string& dir, const std::string& ext,
                        const std::function<void(const std::string&)>& load, double max_seconds) {
  for (const auto& c : cases) {
    const std::string path = put(dir + "/" + c.name + ext, c.text);
    expect_refused([&] { load(path); }, path, c.expected, c.name, max_seconds);
  }
}

}  // namespace gs::test
