// SPDX-License-Identifier: MIT
#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

namespace gs {

Progress::Progress(std::string label, long total, bool quiet)
    : label_(std::move(label)), total_(total), enabled_(!quiet && ::isatty(STDERR_FILENO)) {
  start_ = last_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { finish(); }

void Progress::update(long done) {
  if (!enabled_ || finished_) return;
  auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  double s = std::chrono::duration<double>(now - start_).count();
  int pct = total_ > 0 ? static_cast<int>(100.0 * done / total_) : 100;
  std::fprintf(stderr, "\r%s %3d%% (%ld/%ld) %.1f s\x1b[K", label_.c_str(), pct, done, total_, s);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  update(total_);
  finished_ = true;
  std::fprintf(stderr, "\n");
}

}  // namespace gs
