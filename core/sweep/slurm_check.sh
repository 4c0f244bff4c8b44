#!/bin/bash
# SPDX-License-Identifier: MIT
# Manual check (not in ctest: daemons in CI are too fragile) that a Slurm allocation can run
# `globalswarm sweep` as it is. It sets up a throwaway one-node Slurm cluster in a
# temporary directory (munged, slurmctld and slurmd as root, private ports and sockets, nothing
# in /etc), runs the small test sweep through Slurm, compares runs.csv and aggregate.csv byte
# for byte with a local `--jobs 1` run, checks that launches which would run the sweep once per
# task are refused, stops every daemon it started and removes the directory.
#
# Usage: core/sweep/slurm_check.sh [GLOBALSWARM [GLOBALSWARM_NOMPI [SWEEP.toml]]]
#   GLOBALSWARM        an MPI build (default: build/globalswarm)
#   GLOBALSWARM_NOMPI  optional: a -DGS_WITH_MPI=OFF build, checked to refuse multi-task launches
#   SWEEP.toml         default: core/sweep/testdata/door_small.toml (6 runs)
# Environment: GS_SLURM_PORT (slurmctld port, slurmd uses +1; default 16817), KEEP=1 keeps the
# directory (logs, outputs).
# Prints PASS/FAIL per check; exits 0 if all passed, 1 if any failed, 77 (skipped) without
# Slurm, munge or Open MPI, or when not run as root.
# Needs: apt-get install --no-install-recommends slurmd slurmctld slurm-client munge (Debian 12:
# Slurm 22.05.8 with the PMIx plugin mpi_pmix_v4), openmpi-bin.
set -u

here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-build/globalswarm}
nompi=${2:-}
sweep=${3:-$here/testdata/door_small.toml}
port=${GS_SLURM_PORT:-16817}

skip() { echo "slurm_check: SKIP: $*"; exit 77; }
for c in slurmctld slurmd srun salloc sbatch sinfo scontrol munged mungekey; do
  command -v "$c" >/dev/null 2>&1 ||
    skip "$c not found: Slurm is not installed (apt-get install --no-install-recommends slurmd slurmctld slurm-client munge)"
done
command -v mpirun >/dev/null 2>&1 || skip "mpirun not found (apt-get install openmpi-bin)"
[ "$(id -u)" = 0 ] || skip "must run as root (it starts munged, slurmctld and slurmd)"
[ -x "$bin" ] || { echo "slurm_check: FAIL: $bin is not an executable"; exit 1; }
[ -z "$nompi" ] || [ -x "$nompi" ] || { echo "slurm_check: FAIL: $nompi is not an executable"; exit 1; }
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
[ -z "$nompi" ] || nompi=$(cd "$(dirname "$nompi")" && pwd)/$(basename "$nompi")

W=$(mktemp -d /tmp/gs-slurm-check.XXXXXX)
# munged wants its socket directory (and the path to it) searchable by all, its key private.
chmod 755 "$W"
mkdir -p "$W/etc" "$W/run" "$W/log" "$W/state" "$W/spool" "$W/out"
chmod 700 "$W/etc" "$W/log"
export SLURM_CONF=$W/etc/slurm.conf

started=()  # "name pidfile" of every daemon this script started
teardown() {
  [ -f "$W/run/slurmctld.pid" ] && timeout 20 scontrol shutdown >/dev/null 2>&1
  local i
  for ((i = ${#started[@]} - 1; i >= 0; i--)); do  # slurmd, slurmctld, then munged
    local entry=${started[i]}
    local name=${entry%% *} pidfile=${entry#* } pid
    pid=$(cat "$pidfile" 2>/dev/null) || continue
    # Only a process of this cluster: its command line names this directory's files.
    grep -qa "$W" "/proc/$pid/cmdline" 2>/dev/null || continue
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -0 "$pid" 2>/dev/null && { echo "slurm_check: $name ($pid) did not stop: killed"; kill -9 "$pid"; }
  done
  if [ "${KEEP:-0}" = 1 ]; then echo "slurm_check: kept $W"; else rm -rf "$W"; fi
}
trap teardown EXIT
trap 'exit 1' INT TERM

# --- the throwaway cluster -------------------------------------------------------------------
mungekey -c -k "$W/etc/munge.key" || { echo "slurm_check: FAIL: mungekey"; exit 1; }
munged --key-file="$W/etc/munge.key" --socket="$W/run/munge.sock" --pid-file="$W/run/munged.pid" \
  --log-file="$W/log/munged.log" --seed-file="$W/etc/munged.seed" ||
  { echo "slurm_check: FAIL: munged did not start:"; cat "$W/log/munged.log"; exit 1; }
started+=("munged $W/run/munged.pid")

cat >"$SLURM_CONF" <<EOF
ClusterName=gs-throwaway
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$W/run/munge.sock
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/run/slurmctld.pid
SlurmdPidFile=$W/run/slurmd.pid
SlurmctldLogFile=$W/log/slurmctld.log
SlurmdLogFile=$W/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
# none, as on many sites: a plain srun then has no PMIx, which must be refused (below).
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
InactiveLimit=0
KillWait=5
NodeName=localhost CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" || { echo "slurm_check: FAIL: slurmctld did not start"; exit 1; }
started+=("slurmctld $W/run/slurmctld.pid")
slurmd -f "$SLURM_CONF" -N localhost || { echo "slurm_check: FAIL: slurmd did not start"; exit 1; }
started+=("slurmd $W/run/slurmd.pid")
state=
for _ in $(seq 60); do
  state=$(sinfo -h -n localhost -o %t 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.5
done
if [ "$state" != idle ]; then
  echo "slurm_check: FAIL: the node is not idle after 30 s (state '$state'); logs:"
  tail -n 20 "$W/log/slurmctld.log" "$W/log/slurmd.log"
  exit 1
fi
echo "slurm_check: $(srun --version), $(mpirun --version 2>&1 | head -n 1), node localhost CPUs=2, in $W"

# --- the checks ------------------------------------------------------------------------------
# Root and a short MPI_Init for mpirun (as in the ctest of mpirun -n 3); 3 tasks on 2 CPUs
# need --overcommit (-O).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_pml=ob1 MPIEXEC_TIMEOUT=150
passed=0 failed=0
pass() { echo "PASS $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1: $2"; [ -f "$W/out/$1.log" ] && sed 's/^/    | /' "$W/out/$1.log" | tail -n 30; failed=$((failed + 1)); }

# launch NAME CMD...: runs CMD with the sweep's output in $W/out/NAME, log in $W/out/NAME.log.
launch() {
  local name=$1; shift
  timeout 180 "$@" >"$W/out/$name.log" 2>&1
}

# The same runs.csv and aggregate.csv as --jobs 1, and the workers (not rank 0) ran the runs.
same_as_local() {
  local name=$1 rc=$2 d=$W/out/$1
  if [ "$rc" != 0 ]; then fail "$name" "exit code $rc"; return; fi
  if ! cmp -s "$W/out/local/runs.csv" "$d/runs.csv"; then fail "$name" "runs.csv differs from --jobs 1"; return; fi
  if ! cmp -s "$W/out/local/aggregate.csv" "$d/aggregate.csv"; then fail "$name" "aggregate.csv differs"; return; fi
  if ! grep -q "MPI: 2 worker ranks" "$W/out/$name.log"; then fail "$name" "not 2 MPI worker ranks"; return; fi
  if grep -q "	thread" "$d/journal.log"; then fail "$name" "runs ran on local threads"; return; fi
  pass "$name"
  echo "     runs.csv identical to --jobs 1 ($(($(wc -l <"$d/runs.csv") - 1)) runs; $(cut -f3 "$d/journal.log" | grep -c rank1) on rank1, $(cut -f3 "$d/journal.log" | grep -c rank2) on rank2)"
}

# Refused on every task with `pattern` in the message, exit code `want`, and DIR never created.
refused() {
  local name=$1 rc=$2 want=$3 pattern=$4 tasks=$5 n
  n=$(grep -c -- "$pattern" "$W/out/$name.log")
  if [ "$rc" != "$want" ]; then fail "$name" "exit code $rc, expected $want"; return; fi
  if [ "$n" -lt "$tasks" ]; then fail "$name" "'$pattern' in $n task messages, expected $tasks"; return; fi
  if [ -e "$W/out/$name" ]; then fail "$name" "DIR was created"; return; fi
  pass "$name"
  echo "     exit $rc, refused ($n task messages): $(grep -m1 -o -- "error: .*" "$W/out/$name.log" | cut -c1-160)..."
}

"$bin" sweep "$sweep" --out "$W/out/local" --jobs 1 --quiet >"$W/out/local.log" 2>&1
rc=$?
if [ "$rc" = 0 ] && [ -s "$W/out/local/runs.csv" ]; then pass local_jobs1; else fail local_jobs1 "exit code $rc"; exit 1; fi

launch srun_pmix srun --mpi=pmix -O -n 3 "$bin" sweep "$sweep" --out "$W/out/srun_pmix"
same_as_local srun_pmix $?

SLURM_MPI_TYPE=pmix launch srun_env_pmix srun -O -n 3 "$bin" sweep "$sweep" --out "$W/out/srun_env_pmix"
same_as_local srun_env_pmix $?

# mpirun reads the allocation (3 slots, no -n, no hostfile) and starts its daemon through srun.
launch salloc_mpirun salloc -O -n 3 mpirun "$bin" sweep "$sweep" --out "$W/out/salloc_mpirun"
same_as_local salloc_mpirun $?

printf '#!/bin/sh\nexec mpirun "%s" sweep "%s" --out "%s"\n' "$bin" "$sweep" "$W/out/sbatch_mpirun" >"$W/job.sh"
launch sbatch_mpirun sbatch --wait -O -n 3 -o "$W/out/sbatch_mpirun.job.log" "$W/job.sh"
rc=$?
cat "$W/out/sbatch_mpirun.job.log" >>"$W/out/sbatch_mpirun.log" 2>/dev/null
same_as_local sbatch_mpirun $rc

# Without PMIx (or PMI) the tasks cannot find each other: each would be a 1-rank job running the
# whole sweep, so the command must refuse it.
launch srun_mpi_none srun --mpi=none -O -n 3 "$bin" sweep "$sweep" --out "$W/out/srun_mpi_none"
refused srun_mpi_none $? 2 "launch with \`srun --mpi=pmix\`" 3

launch srun_plain srun -O -n 3 "$bin" sweep "$sweep" --out "$W/out/srun_plain"  # MpiDefault=none
refused srun_plain $? 2 "launch with \`srun --mpi=pmix\`" 3

if [ -n "$nompi" ]; then
  launch nompi_srun_pmix srun --mpi=pmix -O -n 3 "$nompi" sweep "$sweep" --out "$W/out/nompi_srun_pmix"
  refused nompi_srun_pmix $? 2 "built without MPI" 3
  launch nompi_salloc_mpirun salloc -O -n 3 mpirun "$nompi" sweep "$sweep" --out "$W/out/nompi_salloc_mpirun"
  # mpirun stops the other ranks once one has failed: at least one message, mpirun's exit code 2.
  refused nompi_salloc_mpirun $? 2 "built without MPI" 1
fi

echo "slurm_check: $passed passed, $failed failed"
[ "$failed" = 0 ]
