// SPDX-License-Identifier: MIT
// The MPI path of a sweep: rank 0 coordinates, ranks 1..K-1 work.
//
// Why it is behind this small interface: MPI is an optional dependency (CMake option
// GS_WITH_MPI); only mpi_on.cpp includes <mpi.h>, and mpi_off.cpp stands in when MPI is not
// built. MPI is initialised only when a launcher started the process (mpirun/mpiexec, or srun
// with PMIx/PMI), so a plain `globalswarm sweep` never pays for MPI_Init. Rank and size always
// come from MPI itself (MPI_Comm_rank/size); the launcher's environment only says "launched".
//
// Protocol (all messages to or from rank 0; only each rank's main thread calls MPI, so
// MPI_THREAD_FUNNELED suffices):
//   worker -> 0  HELLO  int: the worker's number of run slots (its --jobs threads)
//   0 -> worker  WORK   one uint64 run index, in reply to HELLO (two per slot: one run in
//                       flight and the next one queued) or to RESULT
//   worker -> 0  RESULT the run's journal payload (chars)
//   0 -> worker  STOP   empty, in reply when no run is left; a worker ends after two per slot
// Rank 0 polls with MPI_Iprobe and short sleeps: blocking probes busy-spin a core in Open MPI.
#pragma once

#include <string>
#include <vector>

#include "core/sweep/executor.h"

namespace gs::sweep::mpi {

/// True when this binary was built with MPI.
bool built();
/// True when the environment shows an MPI launcher (Open MPI, MPICH/PMI, PMIx, or srun with
/// more than one task).
bool launched();
/// The number of ranks the launcher's environment announces (1 if none); used only by a binary
/// built without MPI, which refuses a launch of more than one rank (each would run the whole sweep).
int launcher_size();
/// The rank the launcher's environment announces (0 if none); same use.
int launcher_rank();
/// True for an srun step of several tasks that has no MPI process management (srun --mpi=none,
/// or a plain srun where MpiDefault=none): no PMIx, PMI or mpirun variables. MPI cannot join
/// such tasks into one job, so the MPI path refuses it before MPI_Init.
bool srun_without_pmi();

/// MPI_Init_thread / MPI_Finalize. Throws gs::Error on a launch that gives one rank per task
/// (srun without --mpi=pmix: srun_without_pmi() before MPI_Init, or size 1 after it) or when MPI
/// is not built.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// MPI_Abort(MPI_COMM_WORLD, code): ends every rank.
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

/// Broadcasts `s` from rank 0 to every rank.
void broadcast(std::string& s);

/// Rank 0: hands `pending` out to the workers, one run at a time per free slot, and passes each
/// payload to on_result. Returns when every worker has stopped.
void coordinate(const std::vector<std::size_t>& pending, const ResultFn& on_result);

/// Ranks > 0: runs what rank 0 hands out on `slots` threads until stopped.
void work(int slots, const RunFn& fn, const std::string& worker_name);

}  // namespace gs::sweep::mpi
