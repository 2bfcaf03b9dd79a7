#!/usr/bin/env bash
# One shard of a trussmorph sweep per array task (docs/cluster.md).
#   sbatch --array=0-7 experiments/slurm/sweep.sbatch sweep.json out/runs.csv
#   then: trussmorph merge out/runs.shard-*-of-8.csv -o out/runs.csv
#SBATCH --job-name=trussmorph-sweep
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=2G
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

SPEC=${1:?usage: sbatch --array=0-N experiments/slurm/sweep.sbatch SWEEP.json OUT/runs.csv}
OUT=${2:?usage: sbatch --array=0-N experiments/slurm/sweep.sbatch SWEEP.json OUT/runs.csv}
TRUSSMORPH=${TRUSSMORPH:-${SLURM_SUBMIT_DIR:-.}/build/release/experiments/trussmorph}

# The shard comes from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (and _MIN); --resume makes a
# resubmitted task keep the rows its killed predecessor finished.
exec "$TRUSSMORPH" sweep "$SPEC" -o "$OUT" -j "${SLURM_CPUS_PER_TASK:-1}" --resume
