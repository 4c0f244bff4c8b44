// SPDX-License-Identifier: MIT
// gs::render::PngWriterPool: PNG encoding on worker threads.
//
// Why it exists: encoding a 1280x720 frame costs about as much CPU as rendering it, and the
// renderer runs best on one thread (llvmpipe parallelises internally). Handing each frame to a
// pool lets the next frame render while earlier ones encode, so both cores work. The queue is
// bounded: submit() blocks when `max_queued` frames wait, so memory stays small for long runs.
//
// Frames are written by write_frame_png (no row filter; see render/frame_png.h for the
// measurements behind the default zlib level 3).
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_png.h"

namespace gs::render {

class PngWriterPool {
 public:
  /// threads <= 0: one per hardware thread. max_queued <= 0: 2 per thread.
  explicit PngWriterPool(int threads = 0, int zlib_level = 3, int max_queued = 0);
  /// Waits for the queued frames; errors are swallowed here (call finish() to see them).
  ~PngWriterPool();
  PngWriterPool(const PngWriterPool&) = delete;
  PngWriterPool& operator=(const PngWriterPool&) = delete;

  /// Queues `image` for writing to `path` (atomically). Rethrows the first earlier write error.
  void submit(std::string path, Image image);
  /// Waits until every queued frame is written; rethrows the first write error (gs::Error).
  void finish();
  int threads() const { return static_cast<int>(workers_.size()); }
  long written() const;

 private:
  struct Job {
    std::string path;
    Image image;
  };
  void work();
  void rethrow_locked();

  int level_;
  std::size_t max_queued_;
  mutable std::mutex mu_;
  std::condition_variable has_job_, has_room_, idle_;
  std::deque<Job> jobs_;
  int busy_ = 0;
  long written_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace gs::render
