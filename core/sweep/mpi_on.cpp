// SPDX-License-Identifier: MIT
// The MPI coordinator and workers (see mpi.h for the protocol). The only file that includes <mpi.h>.
#include <mpi.h>

#include <fmt/format.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/sweep/mpi.h"

namespace gs::sweep::mpi {
namespace {

constexpr int kHello = 1, kWork = 2, kResult = 3, kStop = 4;

// Sleep between empty polls. Short enough that hand-out latency stays far below 1 ms, long
// enough that a waiting rank uses almost no CPU (it shares the cores with the workers).
constexpr auto kPollSleep = std::chrono::microseconds(50);

// Runs in flight per worker slot: the next index is already there when a run ends, so a worker
// never waits for the round trip to rank 0 (on a busy machine each wake-up of a sleeping
// process can take milliseconds). Costs at most one run of imbalance per slot at the end.
constexpr int kDepth = 2;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw Error(fmt::format("MPI: {} failed (code {})", what, rc));
}

}  // namespace

bool built() { return true; }

Session::Session() {
  // Open MPI 4.1 aborts such a launch in MPI_Init with a banner and exit code 1 on every task;
  // other MPIs may instead start each task as a singleton. Either way, say what to do first.
  if (srun_without_pmi())
    throw Error(
        fmt::format("srun started {} tasks without MPI process management (srun --mpi=none, or a plain srun "
                    "where MpiDefault=none), so each task would run the whole sweep: launch with "
                    "`srun --mpi=pmix` (or export SLURM_MPI_TYPE=pmix), or run mpirun inside salloc/sbatch",
                    std::getenv("SLURM_STEP_NUM_TASKS")));
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  const char* n = std::getenv("SLURM_STEP_NUM_TASKS");
  if (size_ == 1 && n && std::atoi(n) > 1) {
    MPI_Finalize();
    throw Error(
        fmt::format("srun started {} tasks but MPI sees each as a separate 1-rank job (every task would run "
                    "the whole sweep): launch with `srun --mpi=pmix` (or export SLURM_MPI_TYPE=pmix)",
                    n));
  }
}

Session::~Session() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void Session::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void broadcast(std::string& s) {
  unsigned long long n = s.size();
  check(MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
  s.resize(n);
  if (n) check(MPI_Bcast(s.data(), int(n), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

void coordinate(const std::vector<std::size_t>& pending, const ResultFn& on_result) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int workers = size - 1;
  int hellos = 0;
  long slots = 0, stopped = 0;
  std::size_t next = 0;
  std::string buf;
  auto reply = [&](int dest) {
    if (next < pending.size()) {
      std::uint64_t i = pending[next++];
      check(MPI_Send(&i, 1, MPI_UINT64_T, dest, kWork, MPI_COMM_WORLD), "MPI_Send");
    } else {
      check(MPI_Send(nullptr, 0, MPI_UINT64_T, dest, kStop, MPI_COMM_WORLD), "MPI_Send");
      ++stopped;
    }
  };
  while (hellos < workers || stopped < slots) {
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(kPollSleep);
      continue;
    }
    if (st.MPI_TAG == kHello) {
      int n = 0;
      check(MPI_Recv(&n, 1, MPI_INT, st.MPI_SOURCE, kHello, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
      ++hellos;
      slots += long(n) * kDepth;
      for (int k = 0; k < n * kDepth; ++k) reply(st.MPI_SOURCE);
    } else if (st.MPI_TAG == kResult) {
      int len = 0;
      MPI_Get_count(&st, MPI_CHAR, &len);
      buf.assign(std::size_t(len), '\0');
      check(MPI_Recv(buf.data(), len, MPI_CHAR, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
      on_result(std::move(buf));
      reply(st.MPI_SOURCE);
    } else {
      throw Error(fmt::format("MPI: unexpected message tag {} from rank {}", st.MPI_TAG, st.MPI_SOURCE));
    }
  }
}

// One slot: run each index on the main thread as it arrives (no thread hand-off).
void work_inline(const RunFn& fn, const std::string& worker_name) {
  const int one = 1;
  check(MPI_Send(&one, 1, MPI_INT, 0, kHello, MPI_COMM_WORLD), "MPI_Send");
  std::deque<std::size_t> queue;
  int stops = 0;
  while (stops < kDepth || !queue.empty()) {
    for (;;) {  // take every message that is there
      MPI_Status st;
      int flag = 0;
      MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) break;
      if (st.MPI_TAG == kWork) {
        std::uint64_t i = 0;
        check(MPI_Recv(&i, 1, MPI_UINT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        queue.push_back(std::size_t(i));
      } else {
        check(MPI_Recv(nullptr, 0, MPI_UINT64_T, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        ++stops;
      }
    }
    if (queue.empty()) {
      if (stops < kDepth) std::this_thread::sleep_for(kPollSleep);
      continue;
    }
    const std::size_t i = queue.front();
    queue.pop_front();
    const std::string p = fn(i, worker_name);
    check(MPI_Send(p.data(), int(p.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD), "MPI_Send");
  }
}

void work(int slots, const RunFn& fn, const std::string& worker_name) {
  slots = std::max(1, slots);
  if (slots == 1) return work_inline(fn, worker_name);
  std::mutex m;
  std::condition_variable cv;
  std::deque<std::size_t> todo;
  std::deque<std::string> done;
  bool closing = false;
  std::vector<std::thread> pool;
  for (int t = 0; t < slots; ++t)
    pool.emplace_back([&, t] {
      const std::string name = slots > 1 ? fmt::format("{}.{}", worker_name, t) : worker_name;
      for (;;) {
        std::size_t i;
        {
          std::unique_lock<std::mutex> l(m);
          cv.wait(l, [&] { return closing || !todo.empty(); });
          if (todo.empty()) return;
          i = todo.front();
          todo.pop_front();
        }
        std::string p = fn(i, name);
        std::lock_guard<std::mutex> l(m);
        done.push_back(std::move(p));
      }
    });
  check(MPI_Send(&slots, 1, MPI_INT, 0, kHello, MPI_COMM_WORLD), "MPI_Send");
  int stops = 0;
  while (stops < slots * kDepth) {
    bool idle = true;
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      idle = false;
      if (st.MPI_TAG == kWork) {
        std::uint64_t i = 0;
        check(MPI_Recv(&i, 1, MPI_UINT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        {
          std::lock_guard<std::mutex> l(m);
          todo.push_back(std::size_t(i));
        }
        cv.notify_one();
      } else {
        check(MPI_Recv(nullptr, 0, MPI_UINT64_T, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        ++stops;
      }
    }
    std::deque<std::string> out;
    {
      std::lock_guard<std::mutex> l(m);
      out.swap(done);
    }
    for (auto& p : out) {
      idle = false;
      check(MPI_Send(p.data(), int(p.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD), "MPI_Send");
    }
    if (idle) std::this_thread::sleep_for(kPollSleep);
  }
  {
    std::lock_guard<std::mutex> l(m);
    closing = true;
  }
  cv.notify_all();
  for (auto& th : pool) th.join();
}

}  // namespace gs::sweep::mpi
