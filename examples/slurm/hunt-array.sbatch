#!/usr/bin/env bash
# A Slurm job array running one shard of a sweep per task, then (separately) a merge:
#
#   sbatch --array=0-15 examples/slurm/hunt-array.sbatch sweeps/bcsla_fig7_env1.yaml out/fig7
#   # when every task is done:
#   hunt batch --merge out/fig7/shard-* --out out/fig7/all
#
# Each task writes out/fig7/shard-<I>/ (results.csv, aggregate.csv). Options after OUTDIR go
# to `hunt batch` as they are (e.g. --reproducible, --traces). The shard count is the array's
# size at the first submission, kept in OUTDIR/shards: a task that was preempted or failed
# can be resubmitted alone (sbatch --array=5 ... with the same arguments), keeps its slice of
# the 16 and continues with --resume. HUNT_SHARDS=N sets the count explicitly.
# HUNT is the command that runs (default `hunt`); for strategies written in Python, the
# module's command line: HUNT="python3 -m hunt --import my_strategy.py" (words split at
# spaces; the module's path as the compute nodes see it).
#SBATCH --job-name=hunt-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=hunt-%A_%a.log
set -euo pipefail
SWEEP="${1:?usage: sbatch --array=0-(N-1) hunt-array.sbatch SWEEP OUTDIR [BATCH OPTIONS]}"
OUT="${2:?usage: sbatch --array=0-(N-1) hunt-array.sbatch SWEEP OUTDIR [BATCH OPTIONS]}"
shift 2
read -r -a HUNT_CMD <<< "${HUNT:-hunt}"
I="${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task}"
mkdir -p "$OUT"
# A resubmitted task sees only its own small array (SLURM_ARRAY_TASK_COUNT=1), so the count
# comes from the first submission's record.
N="${HUNT_SHARDS:-}"
if [ -z "$N" ] && [ -f "$OUT/shards" ]; then N="$(cat "$OUT/shards")"; fi
N="${N:-${SLURM_ARRAY_TASK_COUNT:?not inside a Slurm array task}}"
if [ ! -f "$OUT/shards" ]; then
  echo "$N" > "$OUT/shards.$I.tmp" && mv -f "$OUT/shards.$I.tmp" "$OUT/shards"
fi
if [ "$(cat "$OUT/shards")" != "$N" ]; then
  echo "hunt-array: $OUT was sharded $(cat "$OUT/shards") ways, not $N (HUNT_SHARDS)" >&2
  exit 2
fi
resume=""
if [ -f "$OUT/shard-$I/results.csv" ]; then resume="--resume"; fi
exec "${HUNT_CMD[@]}" batch "$SWEEP" --shard "$I/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet $resume \
  --out "$OUT/shard-$I" "$@"
