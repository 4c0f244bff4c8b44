// SPDX-License-Identifier: MIT
// TestProcess: a child process for the command-line tests (`globalswarm lights`, `validate`,
// `virtual-rig` run as real processes), with its stdout and stderr merged into one pipe.
//
// Why it exists: the CLI tests start the binary, read what it prints (the virtual rig's first two
// lines), signal it and wait for its exit code, and none of this may hang a test run. One helper
// for all of them, so that every wait has the same meaning: bounded, counted from the call, and
// a child that overstays is killed (SIGKILL) and reported as a test failure. The destructor
// kills and reaps a child that is still running.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace gs::hardware {

class TestProcess {
 public:
  /// Starts `program` with `args` (argv[1..]). A failure to start is a test failure.
  TestProcess(const std::string& program, std::vector<std::string> args);
  ~TestProcess();
  TestProcess(const TestProcess&) = delete;
  TestProcess& operator=(const TestProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Everything read so far from stdout and stderr.
  const std::string& output() const { return output_; }
  /// Line k (0-based) of the output read so far, without its LF ("" if there is none).
  std::string line(int k) const;
  /// Reads output until it holds `n` complete lines, for at most `timeout_s` from this call.
  bool wait_lines(int n, double timeout_s);
  /// Sends a signal (the child must still be running).
  void signal(int sig);
  /// Waits at most `timeout_s` from this call for the exit, reading the output meanwhile. Returns
  /// the exit code, or -1 when it died on a signal or timed out (then it is killed and the test
  /// fails). Calling it again after the exit returns the same code. The default is generous: the
  /// tests run beside others on a loaded machine, and only a hang should fail it.
  int wait(double timeout_s = 60.0);
  /// Seconds from the start to the exit (valid after wait() returned).
  double seconds() const { return seconds_; }

 private:
  void pump(int timeout_ms);
  void drain();

  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string output_;
  int status_ = 0;
  bool done_ = false;
  int code_ = -1;
  double seconds_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace gs::hardware
