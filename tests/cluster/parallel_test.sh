#!/usr/bin/env bash
# GNU parallel as the cluster: a reduced copy of a shipped sweep as 4 shards (2 at a time,
# with a job log), one shard killed with SIGKILL mid-run, `parallel --retry-failed` rerunning
# only that one (hunt batch --resume continues it), the shards merged, and the result
# compared byte for byte with a local unsharded run. (Batch.GnuParallelShards covers the
# uninterrupted case; this is the kill and the rerun.)
#
#   tests/cluster/parallel_test.sh [--hunt PATH]    (default: build/release/hunt)
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
HUNT="$ROOT/build/release/hunt"
if [ "${1:-}" = "--hunt" ]; then HUNT="$(realpath "${2:?--hunt PATH}")"; fi
[ -x "$HUNT" ] || { echo "parallel_test: no hunt at $HUNT (build it first)"; exit 1; }
command -v parallel >/dev/null || { echo "parallel_test: GNU parallel missing (scripts/setup.sh installs it)"; exit 1; }

T="$(mktemp -d /tmp/hunt-parallel.XXXXXX)"
PAR=""
cleanup() {
  if [ -n "$PAR" ]; then kill "$PAR" 2>/dev/null || true; wait "$PAR" 2>/dev/null || true; fi
  rm -rf "$T"
}
trap cleanup EXIT
fail() { echo "parallel_test: FAIL: $*"; [ -f "$T/jobs.log" ] && cat "$T/jobs.log"; exit 1; }

# bcsla_fig7_env1 with its own keys and 3 seeds instead of its 100 (84 episodes, 21 a shard).
SWEEP="$T/fig7_env1_small.yaml"
sed -e "s|^world: \.\./worlds/|world: $ROOT/worlds/|" -e 's|^seeds: {from: 1, count: [0-9]*}|seeds: {from: 1, count: 3}|' \
  "$ROOT/sweeps/bcsla_fig7_env1.yaml" > "$SWEEP"
grep -q "count: 3}" "$SWEEP" || fail "could not reduce sweeps/bcsla_fig7_env1.yaml (its seeds line changed?)"
PER_SHARD=21
OUT="$T/out"
lines() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }

# Each job records its process id so that exactly that process can be killed.
JOB="echo \$\$ > $T/pid-{}; exec $HUNT batch $SWEEP --reproducible --quiet --jobs 1 --resume --shard {}/4 --out $OUT/shard-{}"
parallel --will-cite -j 2 --joblog "$T/jobs.log" "$JOB" ::: 0 1 2 3 &
PAR=$!
killed=0
for _ in $(seq 600); do
  n="$(lines "$OUT/shard-1/results.csv")"
  if [ "$n" -ge 3 ] && [ -f "$T/pid-1" ]; then
    [ "$n" -lt $((PER_SHARD + 1)) ] || fail "shard 1 finished before it could be killed"
    kill -KILL "$(cat "$T/pid-1")"
    killed=1
    break
  fi
  sleep 0.1
done
[ "$killed" = 1 ] || fail "shard 1 wrote no rows within 60 s"
status=0
wait "$PAR" || status=$?
PAR=""
[ "$status" -eq 1 ] || fail "parallel should report one failed job, exit status $status"
kept="$(lines "$OUT/shard-1/results.csv")"
echo "parallel_test: shard 1 killed with $((kept - 1)) of $PER_SHARD episodes written"

parallel --will-cite -j 2 --joblog "$T/jobs.log" --retry-failed || fail "the rerun of the failed shard failed"
for i in 0 1 2 3; do
  [ "$(lines "$OUT/shard-$i/results.csv")" -eq $((PER_SHARD + 1)) ] || fail "shard $i is not complete"
done
# The job log: the four first runs, then one rerun, of shard 1, that succeeded.
[ "$(awk 'NR > 1' "$T/jobs.log" | wc -l)" -eq 5 ] || fail "--retry-failed did not rerun exactly one job"
tail -n 1 "$T/jobs.log" | awk -F'\t' '$7 == 0 && $8 == 0 && $9 ~ /--shard 1\/4/ {ok = 1} END {exit !ok}' \
  || fail "the rerun was not shard 1, or it failed"
"$HUNT" batch --merge "$OUT"/shard-0 "$OUT"/shard-1 "$OUT"/shard-2 "$OUT"/shard-3 --quiet --out "$T/merged" \
  || fail "merge failed"
"$HUNT" batch "$SWEEP" --reproducible --quiet --jobs 2 --out "$T/local" || fail "local run failed"
cmp "$T/merged/results.csv" "$T/local/results.csv" || fail "merged results.csv differs from the local run"
cmp "$T/merged/aggregate.csv" "$T/local/aggregate.csv" || fail "merged aggregate.csv differs from the local run"
echo "parallel_test: PASS: 4 shards, shard 1 killed and rerun with --retry-failed, merge byte-identical to the local run"
