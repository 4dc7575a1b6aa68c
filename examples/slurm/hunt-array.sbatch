#!/usr/bin/env bash
# A Slurm job array running one shard of a sweep per task, then (separately) a merge:
#
#   sbatch --array=0-15 examples/slurm/hunt-array.sbatch sweeps/bcsla_fig7_env1.yaml out/fig7
#   # when every task is done:
#   hunt batch --merge out/fig7/shard-* --out out/fig7/all
#
# Each task writes out/fig7/shard-<I>/ (results.csv, aggregate.csv); a task that was
# preempted or failed can be resubmitted alone and continues with --resume.
#SBATCH --job-name=hunt-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=hunt-%A_%a.log
set -euo pipefail
SWEEP="${1:?usage: sbatch --array=0-(N-1) hunt-array.sbatch SWEEP OUTDIR}"
OUT="${2:?usage: sbatch --array=0-(N-1) hunt-array.sbatch SWEEP OUTDIR}"
HUNT="${HUNT:-hunt}"
I="${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task}"
N="${SLURM_ARRAY_TASK_COUNT:?not inside a Slurm array task}"
mkdir -p "$OUT"
resume=""
if [ -f "$OUT/shard-$I/results.csv" ]; then resume="--resume"; fi
exec "$HUNT" batch "$SWEEP" --shard "$I/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet $resume \
  --out "$OUT/shard-$I"
