#!/usr/bin/env bash
# examples/slurm/hunt-array.sbatch on a real one-node Slurm cluster (Debian's munge and
# slurm-wlm daemons on this machine, as root): a reduced copy of a shipped sweep as a 4-task
# job array, one task killed mid-run and resubmitted alone (it resumes), the shards merged,
# and the result compared byte for byte with a local unsharded run.
#
#   tests/cluster/slurm_test.sh [--hunt PATH]      (default: build/release/hunt)
#
# Everything (configuration, munge key and socket, state, logs, outputs) lives in one
# temporary directory; the daemons are started here, in the foreground of background jobs
# (no systemd needed), and stopped on exit, whatever happens. Nothing in /etc is touched.
# Exit status 0 when the merge matches; 1 with the daemons' logs otherwise.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
HUNT="$ROOT/build/release/hunt"
if [ "${1:-}" = "--hunt" ]; then HUNT="$(realpath "${2:?--hunt PATH}")"; fi
[ -x "$HUNT" ] || { echo "slurm_test: no hunt at $HUNT (build it first)"; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "slurm_test: must run as root (it starts munged, slurmctld, slurmd)"; exit 1; }
for b in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$b" >/dev/null || { echo "slurm_test: $b missing (scripts/setup.sh installs munge, slurmctld, slurmd, slurm-client)"; exit 1; }
done

T="$(mktemp -d /tmp/hunt-slurm.XXXXXX)"
PIDS=()
fail() {
  echo "slurm_test: FAIL: $*"
  for f in "$T"/log/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done
  exit 1
}
cleanup() {
  # Only the daemons this script started, by their process ids.
  for ((k = ${#PIDS[@]} - 1; k >= 0; k--)); do kill "${PIDS[k]}" 2>/dev/null || true; done
  for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$T"
}
trap cleanup EXIT
chmod 711 "$T"
mkdir -p "$T/log" "$T/state" "$T/spool" "$T/munge" "$T/run"
chmod 711 "$T/munge"

# munge: a private daemon with its own key and socket (slurm.conf's AuthInfo points at it).
mungekey --create --keyfile="$T/munge/munge.key" --force >/dev/null
munged --foreground --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.sock" \
  --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/munged.seed" \
  --log-file="$T/log/munged.log" >>"$T/log/munged.out.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$T/munge/munge.sock" ] && break; sleep 0.1; done
[ -S "$T/munge/munge.sock" ] || fail "munged did not start"

# One node named after this host, on loopback. In a container: process tracking without
# cgroups (proctrack/linuxproc, task/none), no accounting; consumable CPUs so that two
# 1-CPU tasks run at once on a 2-core machine.
NODE="$(hostname -s)"
CPUS="$(nproc)"
export SLURM_CONF="$T/slurm.conf"
cat > "$SLURM_CONF" <<EOF
ClusterName=hunttest
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.sock
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool/%n
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SchedulerType=sched/backfill
KillWait=2
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=hunt Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" >>"$T/log/slurmctld.out.log" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" >>"$T/log/slurmd.out.log" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 120); do
  state="$(sinfo -h -n "$NODE" -o %T 2>/dev/null || true)"
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || fail "node $NODE is not idle after 60 s (state: '$state')"

# The sweep: bcsla_fig7_env1 with its own keys, 5 seeds instead of its 100 (140 episodes), its
# world named by absolute path so it can be read from the temporary directory.
SWEEP="$T/fig7_env1_small.yaml"
sed -e "s|^world: \.\./worlds/|world: $ROOT/worlds/|" -e 's|^seeds: {from: 1, count: [0-9]*}|seeds: {from: 1, count: 5}|' \
  "$ROOT/sweeps/bcsla_fig7_env1.yaml" > "$SWEEP"
grep -q "count: 5}" "$SWEEP" || fail "could not reduce sweeps/bcsla_fig7_env1.yaml (its seeds line changed?)"
TOTAL=140
PER_TASK=$((TOTAL / 4))
OUT="$T/out"

wait_job() {  # until no task of job $1 is queued or running (at most $2 s)
  for _ in $(seq $(($2 * 5))); do
    [ -z "$(squeue -h -j "$1" -o %i 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "job $1 still queued or running after $2 s"
}
lines() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }

submit() {  # submit ARRAY-SPEC: prints the job id
  sbatch --parsable --array="$1" --cpus-per-task=1 --chdir="$T" --output="$T/log/task-%A_%a.log" \
    --export=ALL,HUNT="$HUNT" "$ROOT/examples/slurm/hunt-array.sbatch" "$SWEEP" "$OUT" --reproducible
}

t0=$(date +%s)
JOB="$(submit 0-3)" || fail "sbatch refused the array"
# Kill task 1 hard once it has written a row or two, well before it is done.
killed=0
for _ in $(seq 600); do
  n="$(lines "$OUT/shard-1/results.csv")"
  if [ "$n" -ge 3 ]; then
    [ "$n" -lt $((PER_TASK + 1)) ] || fail "task 1 finished before it could be killed"
    scancel --full --signal=KILL "${JOB}_1"
    killed=1
    break
  fi
  sleep 0.1
done
[ "$killed" = 1 ] || fail "task 1 wrote no rows within 60 s"
wait_job "$JOB" 300
kept="$(lines "$OUT/shard-1/results.csv")"
[ "$kept" -lt $((PER_TASK + 1)) ] || fail "the killed task 1 has all its rows ($kept lines)"
for i in 0 2 3; do
  [ "$(lines "$OUT/shard-$i/results.csv")" -eq $((PER_TASK + 1)) ] || fail "task $i did not finish its $PER_TASK episodes"
done
echo "slurm_test: array job $JOB: tasks 0, 2, 3 done; task 1 killed with $((kept - 1)) of $PER_TASK episodes written"
# The rows the killed task completed (a torn last row is dropped on resume) must survive.
complete="$(tr -cd '\n' < "$OUT/shard-1/results.csv" | wc -c)"
head -n "$complete" "$OUT/shard-1/results.csv" > "$T/killed_rows.csv"

# Resubmitted alone: it must keep its slice of four and continue where it stopped.
JOB2="$(submit 1)" || fail "sbatch refused the resubmission"
wait_job "$JOB2" 300
[ "$(lines "$OUT/shard-1/results.csv")" -eq $((PER_TASK + 1)) ] || fail "resubmitted task 1 did not complete its slice"
head -n "$complete" "$OUT/shard-1/results.csv" | cmp -s - "$T/killed_rows.csv" \
  || fail "the resubmitted task 1 did not keep the rows written before the kill (no resume?)"
"$HUNT" batch --merge "$OUT"/shard-0 "$OUT"/shard-1 "$OUT"/shard-2 "$OUT"/shard-3 --quiet --out "$T/merged" \
  || fail "merge failed"
t1=$(date +%s)

"$HUNT" batch "$SWEEP" --reproducible --quiet --jobs "$CPUS" --out "$T/local" || fail "local run failed"
cmp "$T/merged/results.csv" "$T/local/results.csv" || fail "merged results.csv differs from the local run"
cmp "$T/merged/aggregate.csv" "$T/local/aggregate.csv" || fail "merged aggregate.csv differs from the local run"
echo "slurm_test: PASS: 4-task array, task 1 killed and resumed, merge byte-identical to the local run ($((t1 - t0)) s on Slurm)"
