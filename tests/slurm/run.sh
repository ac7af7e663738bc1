#!/bin/bash
# The cluster path of docs/experiments.md on a real SLURM: starts a one-node SLURM cluster
# (munged, slurmctld, slurmd from Debian's slurm-wlm and munge, every file
# under one temporary folder), submits its array script as written
# there (extracted from that file, so the two cannot drift apart), merges the
# shards and compares the merged CSV byte for byte with an unsharded run.
# Then the failure path: one array task cancelled -> merge refuses and names
# the missing shard; that task resubmitted alone -> merge succeeds. Last, the
# GNU parallel lines there, compared the same way.
#
#   tests/slurm/run.sh GRASPACK_BINARY SOURCE_DIR
#
# Exit 0: passed; 1: failed; 77: SLURM cannot run here (the reason printed).
# Everything it starts it stops (trap), also on failure; it writes only
# inside its temporary folder.
set -euo pipefail
GP=$(realpath "$1")
SRC=$(realpath "$2")
T=$(mktemp -d "${TMPDIR:-/tmp}/graspack-slurm.XXXXXX")
PIDS=()
cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then scancel --quiet --user "$(id -un)" 2>/dev/null || true; fi
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    for f in "$T"/*.log "$T"/job-*.out; do [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done
  fi
  rm -rf "$T"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }

for b in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$b" > /dev/null || PATH="$PATH:/usr/sbin" command -v "$b" > /dev/null ||
    skip "$b is not installed (Debian packages slurm-wlm and munge; scripts/setup.sh installs them)"
done
export PATH="$PATH:/usr/sbin"
[ "$(id -u)" -eq 0 ] || skip "the SLURM daemons need root here (slurmd starts jobs as their users)"

free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
HOST=$(hostname -s)
mkdir -p "$T/state" "$T/spool" "$T/munge"
chmod 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/socket" --pid-file="$T/munge/munged.pid" \
  --log-file="$T/munged.log" --seed-file="$T/munge/seed" --foreground > "$T/munged.stdout.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$T/munge/socket" ] && break; sleep 0.1; done
[ -S "$T/munge/socket" ] || skip "munged did not start: $(tail -n 3 "$T/munged.log" 2>/dev/null)"

cat > "$T/slurm.conf" <<EOF
ClusterName=graspack-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=graspack1 NodeHostname=$HOST NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=graspack1 Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$T/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" > "$T/slurmctld.stdout.log" 2>&1 &
PIDS+=($!)
slurmd -D -N graspack1 -f "$SLURM_CONF" > "$T/slurmd.stdout.log" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -n graspack1 -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || skip "the node did not come up (state '$state'): $(tail -n 3 "$T/slurmd.log" "$T/slurmctld.log" 2>/dev/null | tr '\n' ' ')"
echo "slurm: one-node cluster up ($(sinfo -V))"

# The array script and GNU parallel lines of docs/experiments.md, as written there.
DOC="$SRC/docs/experiments.md"
awk '/^ +#!\/bin\/bash/{on=1} on&&/^$/{exit} on{sub(/^    /,""); print}' "$DOC" > "$T/array.sh"
grep -q 'graspack run' "$T/array.sh" || fail "no SLURM array script found in $DOC"
awk '/^ +parallel -j/{on=1} on&&/^$/{exit} on{sub(/^    /,""); print}' "$DOC" > "$T/parallel.sh"
grep -q '^parallel' "$T/parallel.sh" || fail "no GNU parallel lines found in $DOC"
EXP=$(grep -o 'experiments/[a-z_]*\.toml' "$T/array.sh" | head -n 1)
OUT=$(grep -o 'results/[a-z_]*\.csv' "$T/array.sh" | grep -v part | head -n 1)
STEM=${OUT%.csv}

workdir() {  # a scratch copy of the data the experiment reads
  rm -rf "$T/$1"; mkdir -p "$T/$1/results"
  cp -r "$SRC/experiments" "$SRC/instances" "$T/$1/"
}
export PATH="$(dirname "$GP"):$PATH"
wait_job() {  # polls instead of sbatch --wait, whose poll interval grows to seconds
  for _ in $(seq 1500); do [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0; sleep 0.2; done
  fail "job $1 did not finish"
}

workdir plain
ms() { echo $(( $(date +%s%N) / 1000000 )); }
secs() { printf '%d.%02d' $(( $1 / 1000 )) $(( $1 % 1000 / 10 )); }
t0=$(ms)
(cd "$T/plain" && graspack run "$EXP" --out "$T/unsharded.csv" --jobs 2 > /dev/null)
t_plain=$(secs $(( $(ms) - t0 )))

# 1. The array, 4 tasks of one CPU each (the node has 2), waited for.
workdir array
t0=$(ms)
job=$(sbatch --parsable --array=1-4 --cpus-per-task=1 --chdir="$T/array" --output="$T/job-%A_%a.out" "$T/array.sh")
wait_job "$job"
t_array=$(secs $(( $(ms) - t0 )))
(cd "$T/array" && graspack merge "$STEM".part-*-of-4.csv --out merged.csv)
cmp "$T/array/merged.csv" "$T/unsharded.csv" || fail "the merged array run differs from the unsharded run"
echo "slurm: 4-task array merged = unsharded, byte for byte (array ${t_array} s from submission to the last task, unsharded ${t_plain} s on 2 threads)"

# 2. One task cancelled: merge refuses, naming it; resubmitted alone: merge succeeds.
workdir cancel
job=$(sbatch --parsable --hold --array=1-4 --cpus-per-task=1 --chdir="$T/cancel" --output="$T/job-%A_%a.out" "$T/array.sh")
scancel "${job}_3"
scontrol release "$job"
wait_job "$job"
set +e
(cd "$T/cancel" && graspack merge "$STEM".part-*-of-4.csv --out merged.csv) > "$T/merge.out" 2> "$T/merge.err"
rc=$?
set -e
[ $rc -ne 0 ] || fail "merge accepted 3 of 4 shards"
grep -q "3 of 4" "$T/merge.err" || fail "merge's refusal does not name the missing shard: $(cat "$T/merge.err")"
[ ! -e "$T/cancel/merged.csv" ] || fail "a refused merge left merged.csv"
echo "slurm: task 3 cancelled -> merge refused: $(head -n 1 "$T/merge.err")"
job=$(sbatch --parsable --array=3 --export=ALL,N=4 --cpus-per-task=1 --chdir="$T/cancel" --output="$T/job-%A_%a.out" "$T/array.sh")
wait_job "$job"
(cd "$T/cancel" && graspack merge "$STEM".part-*-of-4.csv --out merged.csv)
cmp "$T/cancel/merged.csv" "$T/unsharded.csv" || fail "after resubmitting task 3 the merge differs from the unsharded run"
echo "slurm: task 3 resubmitted alone -> merged = unsharded"

# 3. The GNU parallel lines, as written.
workdir parallel
(cd "$T/parallel" && bash "$T/parallel.sh" > /dev/null 2>&1) || fail "the GNU parallel lines of docs/experiments.md failed"
cmp "$T/parallel/$OUT" "$T/unsharded.csv" || fail "the GNU parallel merge differs from the unsharded run"
echo "parallel: docs lines merged = unsharded"
echo "PASSED"
