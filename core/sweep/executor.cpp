// SPDX-License-Identifier: MIT
#include "core/sweep/executor.h"

#include <fmt/format.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace gs::sweep {

int default_jobs() {
  unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(n);
}

void run_local(const std::vector<std::size_t>& pending, int jobs, const RunFn& fn, const ResultFn& on_result) {
  if (pending.empty()) return;
  jobs = std::max(1, std::min<int>(jobs, int(pending.size())));
  if (jobs == 1) {  // no hand-off between threads: on a busy machine every wake-up costs a time slice
    for (std::size_t i : pending) on_result(fn(i, "thread0"));
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::condition_variable cv;
  std::deque<std::string> done;
  std::atomic<bool> cancel{false};
  std::vector<std::thread> pool;
  for (int t = 0; t < jobs; ++t)
    pool.emplace_back([&, t] {
      const std::string name = fmt::format("thread{}", t);
      for (;;) {
        if (cancel) return;
        const std::size_t i = next.fetch_add(1);
        if (i >= pending.size()) return;
        std::string p = fn(pending[i], name);
        {
          std::lock_guard<std::mutex> l(m);
          done.push_back(std::move(p));
        }
        cv.notify_one();
      }
    });
  std::exception_ptr error;
  std::size_t received = 0;
  while (received < pending.size() && !error) {
    std::deque<std::string> batch;
    {
      std::unique_lock<std::mutex> l(m);
      cv.wait(l, [&] { return !done.empty(); });
      batch.swap(done);
    }
    for (auto& p : batch) {
      ++received;
      if (error) continue;
      try {
        on_result(std::move(p));
      } catch (...) {  // e.g. the journal cannot be written: stop handing out runs
        error = std::current_exception();
        cancel = true;
      }
    }
  }
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gs::sweep
