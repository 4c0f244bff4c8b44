// SPDX-License-Identifier: MIT
// A one-line progress display for long work.
//
// It draws "\r<label> 42% (1234/2940) 3.1 s" on stderr when stderr is a terminal and `quiet`
// is false, at most 10 times a second; otherwise it prints nothing at all. Safe to call from one
// thread; for parallel work, have the workers count and one thread call update().
#pragma once

#include <chrono>
#include <string>

namespace gs {

class Progress {
 public:
  Progress(std::string label, long total, bool quiet = false);
  ~Progress();
  void update(long done);
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  long total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gs
