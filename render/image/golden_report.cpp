// SPDX-License-Identifier: MIT
// golden-out/: per-failure PNGs and a .result.json record; index.html is rebuilt from all records
// under an flock, so parallel test processes never lose each other's entries.
#include "render/image/golden_report.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/html.h"

namespace fs = std::filesystem;

namespace gs::render {

FileLock::FileLock(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path + ": cannot open lock file: " + std::strerror(errno));
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno != EINTR) {
      const int err = errno;
      ::close(fd_);
      throw Error(path + ": cannot lock: " + std::strerror(err));
    }
  }
}

FileLock::~FileLock() {
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
}

GoldenOutputs golden_outputs(const std::string& out_dir, const std::string& suite, const std::string& name) {
  GoldenOutputs o;
  o.out_dir = out_dir;
  o.dir = (fs::path(out_dir) / suite).lexically_normal().string();
  const std::string stem = (fs::path(o.dir) / name).string();
  o.actual = stem + ".actual.png";
  o.expected = stem + ".expected.png";
  o.diff = stem + ".diff.png";
  o.record = stem + ".result.json";
  o.index = (fs::path(out_dir) / "index.html").string();
  return o;
}

namespace {

std::string rel(const GoldenOutputs& o, const std::string& p) {
  return fs::path(p).lexically_relative(o.out_dir).string();
}

void rebuild_index(const std::string& out_dir) {
  make_dirs(out_dir);
  FileLock lock((fs::path(out_dir) / ".index.lock").string());
  std::vector<nlohmann::json> records;
  std::error_code ec;  // files of other processes may come and go while we list them
  for (fs::recursive_directory_iterator it(out_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string p = it->path().string();
    if (!p.ends_with(".result.json") || !it->is_regular_file(ec)) continue;
    try {
      records.push_back(nlohmann::json::parse(read_file(p)));
    } catch (const std::exception&) {
      // a record being replaced by another process; the next rebuild picks it up
    }
  }
  std::sort(records.begin(), records.end(),
            [](const auto& a, const auto& b) { return a.value("key", "") < b.value("key", ""); });
  std::string s = fmt::format(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>golden-image failures ({})</title>\n"
      "<style>body{{font-family:sans-serif}} figure{{display:inline-block;margin:4px;width:32%}}"
      " img{{width:100%;image-rendering:pixelated;border:1px solid #888}} pre{{background:#eee;padding:4px}}"
      "</style></head><body>\n<h1>golden-image failures: {}</h1>\n"
      "<p>Expected | actual | diff (expected faded; bright red: difference above max_delta; pale red: within). "
      "Accept with <code>GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden</code>.</p>\n",
      records.size(), records.size());
  for (const auto& r : records) {
    s += fmt::format("<h2>{}</h2>\n<p>baseline: <code>{}</code></p>\n<pre>{}</pre>\n", html_escape(r.value("key", "")),
                     html_escape(r.value("baseline", "")), html_escape(r.value("metrics", "")));
    for (const char* k : {"expected", "actual", "diff"}) {
      const std::string img = r.value(k, "");
      if (!img.empty())
        s += fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}: {}</figcaption></figure>",
                         html_escape(img), k, k, html_escape(img));
    }
    s += "\n";
  }
  s += "</body></html>\n";
  write_file_atomic((fs::path(out_dir) / "index.html").string(), s);
}

}  // namespace

void record_golden_failure(const GoldenOutputs& out, const std::string& key, const Image& actual, const Image* expected,
                           GoldenResult& r) {
  make_dirs(out.dir);
  write_png(out.actual, actual);
  r.actual_path = out.actual;
  nlohmann::json j = {
      {"key", key}, {"baseline", r.baseline_path}, {"metrics", r.metrics.message}, {"actual", rel(out, out.actual)}};
  if (expected) {
    write_png(out.expected, *expected);
    write_png(out.diff, diff_image(actual, *expected, r.metrics.options));
    r.expected_path = out.expected;
    r.diff_path = out.diff;
    j["expected"] = rel(out, out.expected);
    j["diff"] = rel(out, out.diff);
    j["rms"] = r.metrics.rms;
    j["max_delta"] = r.metrics.max_delta;
    j["differing_pixels"] = r.metrics.differing_pixels;
  } else {
    std::error_code ec;  // stale outputs of an earlier comparison would mislead
    fs::remove(out.expected, ec);
    fs::remove(out.diff, ec);
  }
  write_file_atomic(out.record, j.dump(2) + "\n");
  r.index_path = out.index;
  rebuild_index(out.out_dir);
}

void clear_golden_failure(const GoldenOutputs& out) {
  if (!fs::exists(out.record)) return;
  std::error_code ec;
  for (const std::string& p : {out.record, out.actual, out.expected, out.diff}) fs::remove(p, ec);
  rebuild_index(out.out_dir);
}

}  // namespace gs::render
