#!/usr/bin/env bash
# One shard of a trussmorph sweep per array task (docs/cluster.md).
#   sbatch --array=0-7 experiments/slurm/sweep.sbatch sweep.json out/runs.csv
#   then: trussmorph merge out/runs.shard-*-of-8.csv -o out/runs.csv
#   resubmit task 5 alone (it resumes): sbatch --array=5 experiments/slurm/sweep.sbatch sweep.json out/runs.csv 8
#SBATCH --job-name=trussmorph-sweep
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=2G
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

usage="usage: sbatch --array=0-N experiments/slurm/sweep.sbatch SWEEP.json OUT/runs.csv [SHARDS]"
SPEC=${1:?$usage}
OUT=${2:?$usage}
SHARDS=${3:-}
# Slurm runs a copy of this script from its spool directory: the default binary is found from
# the directory sbatch was called in.
TRUSSMORPH=${TRUSSMORPH:-${SLURM_SUBMIT_DIR:-.}/build/release/experiments/trussmorph}
[ -x "$TRUSSMORPH" ] || { echo "sweep.sbatch: no trussmorph at $TRUSSMORPH (set TRUSSMORPH=/path/to/trussmorph)" >&2; exit 66; }

shard=()
if [ -n "$SHARDS" ]; then
  # With SHARDS, the array index is the shard index: any subset of 0..SHARDS-1 can be (re)submitted.
  shard=(--shard "${SLURM_ARRAY_TASK_ID:?sweep.sbatch: not a job array task (sbatch --array=...)}/$SHARDS")
elif [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] &&
  { [ "$SLURM_ARRAY_TASK_COUNT" -lt 2 ] ||
    [ "$SLURM_ARRAY_TASK_COUNT" -ne $((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1)) ]; }; then
  # Without it the sweep shards by the array's own range, which a partial resubmission
  # (--array=5 or --array=1,5) does not describe: it would run a different sharding.
  echo "sweep.sbatch: array --array=$SLURM_ARRAY_TASK_MIN..$SLURM_ARRAY_TASK_MAX with $SLURM_ARRAY_TASK_COUNT tasks is not a" \
    "whole range of shards; give the shard count: sbatch --array=... sweep.sbatch $SPEC $OUT SHARDS" >&2
  exit 64
fi

# Otherwise the shard comes from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (and _MIN); --resume
# makes a resubmitted or requeued task keep the rows its killed predecessor finished.
exec "$TRUSSMORPH" sweep "$SPEC" -o "$OUT" -j "${SLURM_CPUS_PER_TASK:-1}" --resume "${shard[@]}"
