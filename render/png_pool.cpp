// SPDX-License-Identifier: MIT
#include "render/png_pool.h"

#include <algorithm>

#include "render/frame_png.h"

namespace gs::render {

PngWriterPool::PngWriterPool(int threads, int zlib_level, int max_queued) : level_(zlib_level) {
  if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  max_queued_ = static_cast<std::size_t>(max_queued > 0 ? max_queued : 2 * threads);
  workers_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

PngWriterPool::~PngWriterPool() {
  {
    std::unique_lock lock(mu_);
    idle_.wait(lock, [this] { return jobs_.empty() && busy_ == 0; });
    stop_ = true;
  }
  has_job_.notify_all();
  for (auto& t : workers_) t.join();
}

void PngWriterPool::rethrow_locked() {
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void PngWriterPool::submit(std::string path, Image image) {
  {
    std::unique_lock lock(mu_);
    has_room_.wait(lock, [this] { return jobs_.size() < max_queued_ || error_; });
    rethrow_locked();
    jobs_.push_back({std::move(path), std::move(image)});
  }
  has_job_.notify_one();
}

void PngWriterPool::finish() {
  std::unique_lock lock(mu_);
  idle_.wait(lock, [this] { return jobs_.empty() && busy_ == 0; });
  rethrow_locked();
}

long PngWriterPool::written() const {
  std::lock_guard lock(mu_);
  return written_;
}

void PngWriterPool::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mu_);
      has_job_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stop_ and nothing left
      job = std::move(jobs_.front());
      jobs_.pop_front();
      ++busy_;
    }
    has_room_.notify_one();
    std::exception_ptr err;
    try {
      write_frame_png(job.path, job.image, level_);
    } catch (...) {
      err = std::current_exception();
    }
    {
      std::lock_guard lock(mu_);
      --busy_;
      if (err) {
        if (!error_) error_ = err;
        jobs_.clear();  // stop early: the caller sees the error on its next call
      } else {
        ++written_;
      }
    }
    has_room_.notify_all();
    idle_.notify_all();
  }
}

}  // namespace gs::render
