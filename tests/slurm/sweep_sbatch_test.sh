#!/usr/bin/env bash
# experiments/slurm/sweep.sbatch run by bash with the variables Slurm sets for an array task
# (no Slurm needed): the shard each kind of submission gets, and the refusals.
#   sweep_sbatch_test.sh path/to/trussmorph path/to/source-dir
set -euo pipefail
TRUSSMORPH=$(realpath "$1")
SCRIPT=$(realpath "$2")/experiments/slurm/sweep.sbatch
SPEC=$(realpath "$2")/tests/data/sweeps/small.json   # 12 runs
WORK=$(mktemp -d "${TMPDIR:-/tmp}/trussmorph-sbatch.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
export TRUSSMORPH
cd "$WORK"
while read -r name; do unset "$name"; done < <(compgen -e | grep '^SLURM_' || true)

fail() { echo "sweep.sbatch test: FAIL: $*"; exit 1; }
# task ID MIN MAX COUNT [script args...]: runs the script as array task ID of the range MIN..MAX.
task() {
  local id=$1 min=$2 max=$3 count=$4
  shift 4
  SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=$min SLURM_ARRAY_TASK_MAX=$max SLURM_ARRAY_TASK_COUNT=$count \
    SLURM_CPUS_PER_TASK=1 SLURM_SUBMIT_DIR=$WORK bash "$SCRIPT" "$@"
}
run_ids() { tail -n +2 "$1" | cut -d, -f1 | tr '\n' ' '; }

# --array=0-3: task 1 is shard 1 of 4.
task 1 0 3 4 "$SPEC" full/runs.csv >/dev/null
[ "$(run_ids full/runs.shard-1-of-4.csv)" = "1 5 9 " ] || fail "--array=0-3 task 1: $(run_ids full/runs.shard-1-of-4.csv)"

# --array=1-4: task 2 is shard 1 of 4 too (the range's offset is taken off).
task 2 1 4 4 "$SPEC" offset/runs.csv >/dev/null
[ "$(run_ids offset/runs.shard-1-of-4.csv)" = "1 5 9 " ] || fail "--array=1-4 task 2: $(run_ids offset/runs.shard-1-of-4.csv)"

# Task 2 resubmitted alone (--array=2) with the shard count: shard 2 of 4, not the whole sweep.
task 2 2 2 1 "$SPEC" resub/runs.csv 4 >/dev/null
[ "$(run_ids resub/runs.shard-2-of-4.csv)" = "2 6 10 " ] || fail "--array=2 with 4 shards: $(ls resub)"
[ ! -e resub/runs.csv ] || fail "--array=2 with 4 shards wrote the whole sweep"

# ...and without it: refused (64) before anything is written, naming the fix.
set +e
err=$(task 2 2 2 1 "$SPEC" alone/runs.csv 2>&1 >/dev/null)
status=$?
err2=$(task 5 1 5 2 "$SPEC" holes/runs.csv 2>&1 >/dev/null)
status2=$?
err3=$(TRUSSMORPH=$WORK/none task 0 0 3 4 "$SPEC" nobin/runs.csv 2>&1 >/dev/null)
status3=$?
set -e
[ "$status" -eq 64 ] || fail "--array=2 without the shard count exited $status: $err"
[[ $err == *"give the shard count"* ]] || fail "--array=2 without the shard count: $err"
[ "$status2" -eq 64 ] || fail "--array=1,5 without the shard count exited $status2: $err2"
[ ! -e alone ] && [ ! -e holes ] || fail "a refused task wrote output"
[ "$status3" -eq 66 ] && [[ $err3 == *"no trussmorph at $WORK/none"* ]] || fail "missing binary: exit $status3: $err3"
echo "sweep.sbatch test: passed"
