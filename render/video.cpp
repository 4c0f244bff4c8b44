// SPDX-License-Identifier: MIT
#include "render/video.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

extern char** environ;

namespace gs::render {

void encode_video(const std::string& frames_dir, long frame_count, const std::string& out_path,
                  const VideoOptions& opt) {
  if (frame_count <= 0) throw Error("video: no frames to encode");
  if (!(opt.fps > 0.0)) throw Error("video: fps must be positive");
  const std::filesystem::path out(out_path);
  if (out.has_parent_path()) make_dirs(out.parent_path().string());
  const std::string tmp = out_path + ".tmp." + std::to_string(getpid()) + ".mp4";
  const std::string log = out_path + ".tmp." + std::to_string(getpid()) + ".log";
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.6g", opt.fps);
  std::vector<std::string> args = {"ffmpeg",
                                   "-nostdin",
                                   "-y",
                                   "-loglevel",
                                   "error",
                                   "-framerate",
                                   fps,
                                   "-i",
                                   frames_dir + "/frame_%06d.png",
                                   "-frames:v",
                                   std::to_string(frame_count),
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   opt.preset,
                                   "-crf",
                                   std::to_string(opt.crf),
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-movflags",
                                   "+faststart",
                                   tmp};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "ffmpeg", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  auto cleanup = [&] {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    std::filesystem::remove(log, ec);
  };
  if (rc != 0) {
    cleanup();
    throw Error("video: cannot run ffmpeg (install Debian package ffmpeg)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string msg;
    try {
      msg = read_file(log);
    } catch (const Error&) {
    }
    cleanup();
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == '\r')) msg.pop_back();
    throw Error("video: ffmpeg failed writing " + out_path + (msg.empty() ? "" : ": " + msg));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, out_path, ec);
  if (ec) {
    cleanup();
    throw Error("video: cannot rename into " + out_path + ": " + ec.message());
  }
  std::filesystem::remove(log, ec);
}

}  // namespace gs::render
