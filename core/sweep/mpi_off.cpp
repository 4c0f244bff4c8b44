// SPDX-License-Identifier: MIT
// Stand-in for mpi_on.cpp in a build without MPI (GS_WITH_MPI=OFF or MPI not found).
#include <cstdlib>

#include "core/error.h"
#include "core/sweep/mpi.h"

namespace gs::sweep::mpi {

bool built() { return false; }
Session::Session() {
  throw Error("this globalswarm was built without MPI (configure with -DGS_WITH_MPI=ON and libopenmpi-dev)");
}
Session::~Session() = default;
void Session::abort(int code) { std::exit(code); }
void broadcast(std::string&) {}
void coordinate(const std::vector<std::size_t>&, const ResultFn&) {}
void work(int, const RunFn&, const std::string&) {}

}  // namespace gs::sweep::mpi
