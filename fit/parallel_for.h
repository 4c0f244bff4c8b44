// SPDX-License-Identifier: MIT
// A small fork-join loop for the fit's independent simulator replays (stage 2's pushing windows).
//
// Why it exists: each Ceres evaluation of stage 2 replays every pushing window in Box2D, and the
// windows are independent. fn(i) must write only its own output slot, so the results (and
// everything summed from them afterwards, in index order) do not depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace gs::fit {

/// The default number of jobs: the hardware's threads (at least 1).
inline int default_jobs() { return int(std::max(1u, std::thread::hardware_concurrency())); }

/// Runs fn(i) for every i in [0, n) on up to `jobs` threads (the calling thread is one of them),
/// indices handed out in order. If calls throw, the exception of the lowest index is rethrown
/// after all threads have joined.
template <class Fn>
void parallel_for(std::size_t n, int jobs, Fn&& fn) {
  const std::size_t threads = std::min<std::size_t>(n, std::size_t(std::max(1, jobs)));
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace gs::fit
