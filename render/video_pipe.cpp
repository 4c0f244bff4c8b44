// SPDX-License-Identifier: MIT
#include "render/video_pipe.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

extern char** environ;

namespace gs::render {
namespace {

// write() that reports a vanished reader as EPIPE without a SIGPIPE reaching the process: the
// signal is blocked in this thread for the call and one it raised is consumed.
ssize_t write_no_sigpipe(int fd, const void* data, std::size_t n) {
  sigset_t pipe_set, old, pending;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  sigpending(&pending);
  const bool already_pending = sigismember(&pending, SIGPIPE) == 1;
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  const ssize_t w = ::write(fd, data, n);
  const int err = errno;
  // A reader that goes away during a large write raises SIGPIPE even when part of it was
  // written (the call then returns that part): consume whatever this call raised.
  sigset_t after;
  sigpending(&after);
  if (!already_pending && sigismember(&after, SIGPIPE) == 1) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  errno = err;
  return w;
}

}  // namespace

VideoPipe::VideoPipe(const std::string& out, int w, int h, const VideoPipeOptions& o)
    : out_(out), width_(w), height_(h) {
  if (w <= 0 || h <= 0) throw Error("video: the frame size must be positive");
  if (!(o.fps > 0)) throw Error("video: the frame rate must be positive");
  stream_ = out.find("://") != std::string::npos;
  const std::string tag = std::to_string(getpid()) + "." + std::to_string(reinterpret_cast<std::uintptr_t>(this));
  if (!stream_) {
    const std::filesystem::path p(out);
    if (p.has_parent_path()) make_dirs(p.parent_path().string());
    const std::string ext = p.has_extension() ? p.extension().string() : ".mp4";
    tmp_ = out + ".tmp." + tag + ext;
    log_ = out + ".tmp." + tag + ".log";
  } else {
    log_ = (std::filesystem::temp_directory_path() / ("globalswarm-video." + tag + ".log")).string();
  }
  char fps[32], size[32];
  std::snprintf(fps, sizeof fps, "%.6g", o.fps);
  std::snprintf(size, sizeof size, "%dx%d", w, h);
  std::vector<std::string> args = {"ffmpeg",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-video_size",
                                   size,
                                   "-framerate",
                                   fps,
                                   "-i",
                                   "pipe:0",
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2"};
  if (o.mjpeg) {
    // One thread: a threaded encoder holds a frame back until the next one arrives.
    for (const char* a : {"-c:v", "mjpeg", "-threads", "1", "-pix_fmt", "yuvj420p", "-q:v"}) args.push_back(a);
    args.push_back(std::to_string(std::clamp(o.mjpeg_q, 2, 31)));
  } else {
    for (const char* a : {"-c:v", "libx264", "-preset"}) args.push_back(a);
    args.push_back(o.preset);
    args.push_back("-crf");
    args.push_back(std::to_string(o.crf));
    for (const char* a : {"-pix_fmt", "yuv420p"}) args.push_back(a);
    if (o.low_latency || stream_) {
      for (const char* a : {"-tune", "zerolatency", "-g"}) args.push_back(a);
      args.push_back(std::to_string(std::max(1L, std::lround(o.fps))));
    }
  }
  if (stream_) {
    for (const char* a : {"-f", o.mjpeg ? "mpjpeg" : "mpegts"}) args.push_back(a);
    args.push_back(out);
  } else {
    if (!o.mjpeg)
      for (const char* a : {"-movflags", "+faststart"}) args.push_back(a);
    args.push_back(tmp_);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) throw Error(std::string("video: pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, p[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawnp(&pid_, "ffmpeg", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(p[0]);
  if (rc != 0) {
    ::close(p[1]);
    pid_ = -1;
    cleanup();
    throw Error("video: cannot run ffmpeg (install Debian package ffmpeg)");
  }
  fd_ = p[1];
}

VideoPipe::~VideoPipe() {
  if (finished_) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  cleanup();
}

void VideoPipe::abort() {
  if (pid_ > 0) ::kill(pid_, SIGTERM);
}

void VideoPipe::cleanup() {
  std::error_code ec;
  if (!tmp_.empty()) std::filesystem::remove(tmp_, ec);
  if (!log_.empty()) std::filesystem::remove(log_, ec);
}

std::string VideoPipe::fail_message(const std::string& what) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  if (pid_ > 0) {
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  std::string msg;
  try {
    msg = read_file(log_);
  } catch (const Error&) {
  }
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == '\r')) msg.pop_back();
  cleanup();
  finished_ = true;
  return "video: ffmpeg failed " + what + " " + out_ + (msg.empty() ? "" : ": " + msg);
}

void VideoPipe::write(const Image& f) {
  if (finished_ || fd_ < 0) throw Error("video: " + out_ + " is already finished");
  if (f.width != width_ || f.height != height_ || f.channels != 3)
    throw Error("video: a frame of " + std::to_string(f.width) + "x" + std::to_string(f.height) + " for a " +
                std::to_string(width_) + "x" + std::to_string(height_) + " RGB video");
  const auto* p = f.pixels.data();
  std::size_t left = f.pixels.size();
  while (left > 0) {
    const ssize_t n = write_no_sigpipe(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(fail_message("writing"));
    }
    p += n;
    left -= std::size_t(n);
  }
  ++frames_;
}

void VideoPipe::finish() {
  if (finished_) return;
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error(fail_message("writing"));
  finished_ = true;
  if (!stream_) {
    std::error_code ec;
    std::filesystem::rename(tmp_, out_, ec);
    if (ec) {
      cleanup();
      throw Error("video: cannot rename into " + out_ + ": " + ec.message());
    }
  }
  std::error_code ec;
  std::filesystem::remove(log_, ec);
}

}  // namespace gs::render
