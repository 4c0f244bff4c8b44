#!/bin/sh
# SPDX-License-Identifier: MIT
# `mpirun -n 3 globalswarm sweep` (rank 0 coordinates, 2 workers) gives the same runs.csv and
# aggregate.csv, byte for byte, as `--jobs 1`. Without mpirun the capability "mpi" is missing
# (tests/capability.sh): skipped (exit 77), or failed under GS_REQUIRE_ALL=1.
# Usage: sweep_mpi_test.sh GLOBALSWARM SWEEP.toml WORKDIR
set -eu
. "$(dirname "$0")/../../tests/capability.sh"
bin=$1 sweep=$2 work=$3
gs_require mpi "mpirun not found (Debian package openmpi-bin)" command -v mpirun
rm -rf "$work" && mkdir -p "$work"
"$bin" sweep "$sweep" --out "$work/local" --jobs 1 --quiet
mpirun -n 3 "$bin" sweep "$sweep" --out "$work/mpi" </dev/null >"$work/mpi.log" 2>&1 || { cat "$work/mpi.log"; exit 1; }
cat "$work/mpi.log"
cmp "$work/local/runs.csv" "$work/mpi/runs.csv"
cmp "$work/local/aggregate.csv" "$work/mpi/aggregate.csv"
# The workers ran the runs (the journal names who ran each), not rank 0.
grep -q "	rank1	" "$work/mpi/journal.log" || grep -q "	rank2	" "$work/mpi/journal.log"
! grep -q "	thread" "$work/mpi/journal.log"
grep -q "MPI: 2 worker ranks" "$work/mpi.log"
echo "mpirun -n 3: runs.csv and aggregate.csv identical to --jobs 1"
