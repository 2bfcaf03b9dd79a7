#!/usr/bin/env bash
# The long fuzz run of docs/reliability.md: each target, one at a time, for RUNS executions
# (default 10^6) from its seed corpus; new inputs and any crash go under OUT, never into the
# committed corpus. Prints one summary line per target; exit status 1 when a target failed.
#   tests/fuzz/long_run.sh [BUILD_DIR [OUT [RUNS]]]      # defaults: build/sanitize build/fuzz-long 1000000
#   tests/fuzz/long_run.sh build/sanitize build/fuzz-long 1000000 plan_json   # only the named targets
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/sanitize}
out=${2:-build/fuzz-long}
runs=${3:-1000000}
shift $(($# < 3 ? $# : 3))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(structure_json plan_json trace_csv timing_ini mechanics_ini start_file sweep_spec sweep_meta structure_ref)
status=0
for t in "${targets[@]}"; do
  mkdir -p "$out/$t"
  log="$out/$t.log"
  start=$(date +%s)
  "$build/tests/fuzz/${t}_fuzz" -runs="$runs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/$t-" "$out/$t" "tests/fuzz/corpus/${t}_fuzz" >"$log" 2>&1
  rc=$?
  [ $rc -eq 0 ] || status=1
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "$t: exit $rc, ${execs:-?} executions, $(( $(date +%s) - start )) s, corpus $(ls "$out/$t" | wc -l) files" \
       "($(du -sk "$out/$t" | cut -f1) KB), artifacts: $(ls "$out" | grep -c "^$t-")"
done
exit $status
