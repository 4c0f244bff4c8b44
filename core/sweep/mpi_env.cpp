// SPDX-License-Identifier: MIT
// Launcher detection for the MPI path (shared by the MPI and the non-MPI build).
#include <cstdlib>

#include "core/sweep/mpi.h"

namespace gs::sweep::mpi {
namespace {
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}
}  // namespace

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return env_int("SLURM_STEP_NUM_TASKS", 1) > 1;
}

int launcher_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS", "SLURM_NTASKS"})
    if (int n = env_int(v, 0); n > 0) return n;
  return 1;
}

int launcher_rank() {
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "SLURM_PROCID"})
    if (int n = env_int(v, -1); n >= 0) return n;
  return 0;
}

bool srun_without_pmi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return false;
  return env_int("SLURM_STEP_NUM_TASKS", 1) > 1;
}

}  // namespace gs::sweep::mpi
