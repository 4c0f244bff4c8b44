#!/bin/sh
# SPDX-License-Identifier: MIT
# `mpirun -n 2 globalswarm report --quick` (rank 0 writes the report, rank 1 runs every
# simulation) gives the same claims.json and the same figure CSVs, byte for byte, as the report
# made without MPI (the reports_report_quick fixture). Without mpirun the capability "mpi" is
# missing (tests/capability.sh): skipped (exit 77), or failed under GS_REQUIRE_ALL=1.
# Usage: report_mpi_test.sh GLOBALSWARM LOCAL_REPORT_DIR WORKDIR
set -eu
. "$(dirname "$0")/../tests/capability.sh"
bin=$1 local=$2 work=$3
gs_require mpi "mpirun not found (Debian package openmpi-bin)" command -v mpirun
rm -rf "$work" && mkdir -p "$work"
mpirun -n 2 "$bin" report --quick --jobs 2 --out "$work/mpi" </dev/null >"$work/mpi.log" 2>&1 || {
  cat "$work/mpi.log"
  exit 1
}
cat "$work/mpi.log"
cmp "$local/claims.json" "$work/mpi/claims.json"
n=0
for f in "$local"/figures/*.csv; do
  cmp "$f" "$work/mpi/figures/$(basename "$f")"
  n=$((n + 1))
done
[ "$n" -gt 5 ]
test -s "$work/mpi/index.html"
# rank 1 wrote the claim runs into the shared folder
test -s "$work/mpi/runs/door_noise_c1_s5/trajectory.csv"
echo "mpirun -n 2: claims.json and $n figure CSVs identical to the report without MPI"
