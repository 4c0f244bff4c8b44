// SPDX-License-Identifier: MIT
#include "hardware/cli/test_process.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sstream>

extern char** environ;

namespace gs::hardware {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

TestProcess::TestProcess(const std::string& program, std::vector<std::string> args) {
  args.insert(args.begin(), program);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) {
    ADD_FAILURE() << "pipe2 failed";
    done_ = true;
    return;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, p[1], 1);
  posix_spawn_file_actions_adddup2(&fa, p[1], 2);
  t0_ = Clock::now();
  const int rc = posix_spawn(&pid_, program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(p[1]);
  out_fd_ = p[0];
  if (rc != 0) {
    ADD_FAILURE() << "cannot start " << program;
    pid_ = -1;
    done_ = true;
  }
}

TestProcess::~TestProcess() {
  if (!done_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
  }
  if (out_fd_ >= 0) ::close(out_fd_);
}

void TestProcess::pump(int timeout_ms) {
  if (out_fd_ < 0) return;
  pollfd q{out_fd_, POLLIN, 0};
  if (::poll(&q, 1, timeout_ms) > 0) {
    char buf[4096];
    const ssize_t n = ::read(out_fd_, buf, sizeof buf);
    if (n > 0) output_.append(buf, std::size_t(n));
  }
}

void TestProcess::drain() {
  if (out_fd_ < 0) return;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(out_fd_, buf, sizeof buf)) > 0) output_.append(buf, std::size_t(n));
}

std::string TestProcess::line(int k) const {
  std::istringstream in(output_);
  std::string l;
  for (int i = 0; i <= k; ++i)
    if (!std::getline(in, l)) return "";
  return l;
}

bool TestProcess::wait_lines(int n, double timeout_s) {
  const auto start = Clock::now();
  for (;;) {
    int lines = 0;
    for (char c : output_) lines += c == '\n';
    if (lines >= n) return true;
    if (since(start) >= timeout_s) return false;
    pump(20);
  }
}

void TestProcess::signal(int sig) {
  if (!done_ && pid_ > 0) ::kill(pid_, sig);
}

int TestProcess::wait(double timeout_s) {
  if (done_) return code_;
  const auto start = Clock::now();
  while (since(start) < timeout_s) {
    pump(20);
    if (::waitpid(pid_, &status_, WNOHANG) == pid_) {
      seconds_ = since(t0_);
      done_ = true;
      drain();  // the write end closed with the child (and its children, O_CLOEXEC)
      code_ = WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
      return code_;
    }
  }
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, &status_, 0);
  seconds_ = since(t0_);
  done_ = true;
  code_ = -1;
  ADD_FAILURE() << "timed out after " << timeout_s << " s; output so far: " << output_;
  return code_;
}

}  // namespace gs::hardware
