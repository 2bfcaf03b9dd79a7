#!/usr/bin/env bash
# The Slurm recipe of docs/cluster.md, run for real: brings up a single-node Slurm (munged,
# slurmctld, slurmd) from a configuration written into a fresh temporary directory, runs
# experiments/slurm/sweep.sbatch as a job array with the chained merge, kills one task in mid-run
# and resubmits it, requeues another, merges before the array finished, and checks every merged
# runs.csv against the same sweep run unsharded. Every process it starts is ended by its id.
#   slurm_cluster_test.sh path/to/trussmorph path/to/source-dir
set -euo pipefail

TRUSSMORPH_BIN=$(realpath "${1:?usage: slurm_cluster_test.sh TRUSSMORPH SOURCE_DIR}")
SOURCE_DIR=$(realpath "${2:?usage: slurm_cluster_test.sh TRUSSMORPH SOURCE_DIR}")
SBATCH_SCRIPT=$SOURCE_DIR/experiments/slurm/sweep.sbatch
SHARDS=4
START_SECONDS=$SECONDS
# Every wait gives up by then, well before CTest's TIMEOUT (600 s) could kill this shell untrapped.
GIVE_UP=$((SECONDS + 420))

say() { echo "slurm-cluster: $*"; }
fail() {
  say "FAIL: $*"
  exit 1
}

# A Slurm job running this test must not leak its job into ours.
while read -r name; do unset "$name"; done < <(compgen -e | grep '^SLURM_' || true)

for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo python3; do
  command -v "$tool" >/dev/null ||
    fail "cannot run Slurm here: '$tool' is not installed (setup.sh installs slurm-wlm, munge, python3)"
done

# Short absolute paths: munged's socket path must fit in sun_path (108 bytes).
WORK=$(mktemp -d "${TMPDIR:-/tmp}/trussmorph-slurm.XXXXXX")
export SLURM_CONF=$WORK/etc/slurm.conf
MUNGE_SOCKET=$WORK/run/munge.socket
DAEMON_PIDS=()

# Whether process $1 is this shell or one of its children (the scans below, once the daemons are gone).
ours() {
  local pid=$1
  while [ "${pid:-1}" -gt 1 ]; do
    [ "$pid" = "$$" ] && return 0
    pid=$(sed 's/.*) //' "/proc/$pid/stat" 2>/dev/null | cut -d' ' -f2)
  done
  return 1
}

# Every process under this test's SLURM_CONF that is not the test itself: slurmstepd, job shells,
# sweeps, or a daemon that outlived its kill.
processes_of_this_cluster() {
  local env_file pid
  for env_file in /proc/[0-9]*/environ; do
    pid=${env_file#/proc/}
    pid=${pid%/environ}
    if tr '\0' '\n' 2>/dev/null <"$env_file" | grep -qxF "SLURM_CONF=$SLURM_CONF" && ! ours "$pid"; then echo "$pid"; fi
  done
}

stop_pid() {
  local pid=$1 i
  kill -TERM "$pid" 2>/dev/null || return 0
  for i in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
}

cleanup() {
  local status=$? pid left i
  trap - EXIT INT TERM
  # Jobs first, while slurmctld (DAEMON_PIDS[1]) is there to cancel them.
  if [ "${#DAEMON_PIDS[@]}" -ge 3 ] && kill -0 "${DAEMON_PIDS[1]}" 2>/dev/null; then
    scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
    for i in $(seq 50); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  # slurmd, slurmctld, munged: the reverse of the order they started in.
  for ((i = ${#DAEMON_PIDS[@]} - 1; i >= 0; i--)); do stop_pid "${DAEMON_PIDS[$i]}"; done
  for ((i = ${#DAEMON_PIDS[@]} - 1; i >= 0; i--)); do wait "${DAEMON_PIDS[$i]}" 2>/dev/null || true; done
  for pid in $(processes_of_this_cluster); do
    say "ending leftover process $pid: $(tr '\0' ' ' 2>/dev/null </proc/"$pid"/cmdline | cut -c1-80)"
    stop_pid "$pid"
  done
  left=$(processes_of_this_cluster | tr '\n' ' ')
  if [ -n "$left" ]; then
    say "FAIL: processes still running after cleanup: $left"
    status=1
  fi
  if [ "$status" -ne 0 ]; then
    for log in "$WORK"/log/slurmctld.log "$WORK"/log/slurmd.log "$WORK"/log/munged.log; do
      [ -f "$log" ] && { say "--- last lines of $log"; tail -n 15 "$log"; }
    done
    for out in "$WORK"/*/slurm-*.out; do
      [ -f "$out" ] && { say "--- $out"; tail -n 5 "$out"; }
    done
  fi
  rm -rf "$WORK"
  say "$( [ "$status" -eq 0 ] && echo passed || echo failed) in $((SECONDS - START_SECONDS)) s; daemons stopped"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Two free TCP ports (slurmctld, slurmd), chosen at random below the ephemeral range so that two
# runs of this test at once pick different ones.
free_ports() {
  python3 - <<'EOF'
import random, socket, sys
def free(port):
    with socket.socket() as s:
        try:
            s.bind(("0.0.0.0", port))
            return True
        except OSError:
            return False
for _ in range(500):
    port = random.randrange(20000, 32000, 2)
    if free(port) and free(port + 1):
        print(port, port + 1)
        sys.exit(0)
sys.exit("no two free ports in 20000..32000")
EOF
}

write_config() {
  local ctld_port=$1 slurmd_port=$2 node
  node=$(hostname -s)
  cat >"$SLURM_CONF" <<EOF
# Written by tests/slurm/slurm_cluster_test.sh: one node, no cgroups, everything under $WORK.
ClusterName=tm$(basename "$WORK" | tr -dc 'a-z0-9' | cut -c1-20)
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$MUNGE_SOCKET,cred_expire=5
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/run/slurmctld.pid
SlurmdPidFile=$WORK/run/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$WORK/log/jobcomp.txt
MailProg=/bin/true
MpiDefault=none
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=3600
KillWait=2
InactiveLimit=0
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 RealMemory=1024 State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  mkdir -p "$WORK"/{etc,run,key,state,spool,log}
  chmod 755 "$WORK" "$WORK/run"
  chmod 700 "$WORK/key"
  mungekey --create --keyfile="$WORK/key/munge.key" || fail "cannot run Slurm here: mungekey could not create a key"
  munged --foreground --key-file="$WORK/key/munge.key" --socket="$MUNGE_SOCKET" --pid-file="$WORK/run/munged.pid" \
    --seed-file="$WORK/key/munged.seed" --log-file="$WORK/log/munged.log" >>"$WORK/log/munged.log" 2>&1 &
  DAEMON_PIDS+=($!)
  local i
  for i in $(seq 50); do
    [ -S "$MUNGE_SOCKET" ] && munge -n -S "$MUNGE_SOCKET" | unmunge -S "$MUNGE_SOCKET" >/dev/null 2>&1 && return 0
    kill -0 "${DAEMON_PIDS[0]}" 2>/dev/null || break
    sleep 0.1
  done
  fail "cannot run Slurm here: munged did not start: $(first_line 'error|fatal' "$WORK/log/munged.log")"
}

# slurmctld and slurmd in the foreground (-D) so that their ids are ours; up when the node is idle.
start_slurm() {
  local attempt ports i state
  for attempt in 1 2 3; do
    ports=$(free_ports) || fail "cannot run Slurm here: $ports"
    # shellcheck disable=SC2086
    write_config $ports
    slurmctld -D -i -f "$SLURM_CONF" >>"$WORK/log/slurmctld.out" 2>&1 &
    DAEMON_PIDS+=($!)
    slurmd -D -f "$SLURM_CONF" >>"$WORK/log/slurmd.out" 2>&1 &
    DAEMON_PIDS+=($!)
    for i in $(seq 150); do
      state=$(sinfo -h -o %T 2>/dev/null || true)
      if [ "$state" = idle ]; then
        say "cluster up: slurmctld pid ${DAEMON_PIDS[1]} port ${ports% *}, slurmd pid ${DAEMON_PIDS[2]} port ${ports#* }, munged pid ${DAEMON_PIDS[0]}, node $(hostname -s) idle, CPUs=2"
        return 0
      fi
      kill -0 "${DAEMON_PIDS[1]}" 2>/dev/null && kill -0 "${DAEMON_PIDS[2]}" 2>/dev/null || break
      sleep 0.2
    done
    stop_pid "${DAEMON_PIDS[2]}"
    stop_pid "${DAEMON_PIDS[1]}"
    wait "${DAEMON_PIDS[2]}" "${DAEMON_PIDS[1]}" 2>/dev/null || true
    DAEMON_PIDS=("${DAEMON_PIDS[0]}")
    grep -qs 'Address already in use' "$WORK"/log/slurm* && [ "$attempt" -lt 3 ] || break
    say "ports $ports were taken meanwhile; trying others"
    rm -f "$WORK"/log/slurm*
  done
  fail "cannot run Slurm here: slurmctld/slurmd did not bring the node up (node state '${state:-none}'): $(
    first_line 'fatal|error: (unable|cannot|could not|bind)' "$WORK"/log/slurmd.out "$WORK"/log/slurmctld.out \
      "$WORK"/log/slurmd.log "$WORK"/log/slurmctld.log)"
}

# first_line PATTERN FILE...: the first line matching PATTERN (case-insensitive) in the files that exist.
first_line() {
  local pattern=$1 line
  shift
  line=$(grep -h -iE "$pattern" "$@" 2>/dev/null | head -n 1 || true)
  echo "${line:-no error logged}"
}

# "TASK STATE" per job (array tasks one per line, -r), while slurmctld keeps the records.
job_states() { squeue -h -r -t all -j "$1" -o '%i %T' 2>/dev/null | sort -V; }
job_field() { scontrol show job -o "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1; }

TERMINAL='COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE'
# Waits until every task of the job is in a terminal state, logging each change of states.
wait_job() {
  local job=$1 states last="" deadline=$((SECONDS + 180))
  [ "$deadline" -lt "$GIVE_UP" ] || deadline=$GIVE_UP
  while :; do
    states=$(job_states "$job")
    if [ "$states" != "$last" ]; then
      say "job $job: $(echo "$states" | tr '\n' ',' | sed 's/,$//; s/,/, /g')"
      last=$states
    fi
    if [ -n "$states" ] && ! echo "$states" | awk '{print $2}' | grep -vqxE "$TERMINAL"; then return 0; fi
    [ "$SECONDS" -lt "$deadline" ] || fail "job $job not finished in time: $states"
    sleep 0.3
  done
}

expect_states() {
  local job=$1 expected=$2 got
  got=$(job_states "$job" | awk '{print $2}' | sort -u | tr '\n' ' ' | sed 's/ $//')
  [ "$got" = "$expected" ] || fail "job $job: expected state $expected, got: $(job_states "$job" | tr '\n' ' ')"
}

rows_in() { if [ -f "$1" ]; then echo $(($(wc -l <"$1") - 1)); else echo 0; fi; }

# Waits until a task's part has at least $2 rows in its .partial while the task still runs.
wait_rows() {
  local task=$1 want=$2 partial=$3 deadline=$((SECONDS + 120))
  [ "$deadline" -lt "$GIVE_UP" ] || deadline=$GIVE_UP
  while [ "$(rows_in "$partial")" -lt "$want" ]; do
    [ "$SECONDS" -lt "$deadline" ] || fail "task $task did not write $want rows into $partial in time"
    sleep 0.1
  done
  [ "$(job_field "$task" JobState)" = RUNNING ] ||
    fail "task $task is $(job_field "$task" JobState) before it could be interrupted; make the sweep's shards bigger"
}

# The merged runs.csv equals the unsharded one in every column but the wall times
# (docs/csv-columns.md), has each run id of 0..runs-1 once, and all rows 'ok'.
check_equal() {
  python3 - "$1" "$WORK/whole/runs.csv" "$RUNS" <<'EOF' || fail "$1 differs from the unsharded sweep"
import csv, sys
merged_path, whole_path, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
wall = {"plan_wall_s", "sim_wall_s"}
def rows(path):
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    keep = [i for i, name in enumerate(table[0]) if name not in wall]
    return table[0], [[r[i] for i in keep] for r in table[1:]]
header, merged = rows(merged_path)
_, whole = rows(whole_path)
ids = [int(r[header.index("run_id")]) for r in merged]
if sorted(ids) != list(range(runs)):
    missing = sorted(set(range(runs)) - set(ids))
    dups = sorted({i for i in ids if ids.count(i) > 1})
    sys.exit(f"{merged_path}: run ids missing {missing[:10]} duplicated {dups[:10]}")
if merged != whole:
    first = next(i for i, (a, b) in enumerate(zip(merged, whole)) if a != b) if len(merged) == len(whole) else -1
    sys.exit(f"{merged_path}: {len(merged)} rows, unsharded {len(whole)}; first differing row {first}")
print(f"slurm-cluster: {merged_path.split('/')[-2]}/runs.csv equals the unsharded sweep: {len(merged)} rows, "
      f"{len(header) - 2} columns compared (all but plan_wall_s, sim_wall_s), run ids 0..{runs - 1} once each")
EOF
}

# submit_array ARRAY [SHARDS]: the script as a user submits it, resized to this 2-CPU node, with
# relative paths, from the scenario's directory.
submit_array() {
  sbatch --parsable --array="$1" --cpus-per-task=1 --mem-per-cpu=100M "$SBATCH_SCRIPT" sweep.json out/runs.csv ${2:+"$2"}
}

submit_merge() {
  sbatch --parsable --dependency="afterok:$1" --output=merge-%j.out --wrap \
    "$TRUSSMORPH_BIN merge out/runs.shard-*-of-$SHARDS.csv -o out/runs.csv"
}

# submit_with_merge ARRAY [SHARDS]: sets ARRAY to the array job and MERGE to the merge chained on it.
submit_with_merge() {
  ARRAY=$(submit_array "$@")
  MERGE=$(submit_merge "$ARRAY")
}

# Waits for each job in turn; every task of it must have COMPLETED.
wait_completed() {
  local job
  for job in "$@"; do
    wait_job "$job"
    expect_states "$job" COMPLETED
  done
}

# A new directory per scenario: the sweep file, then sbatch from there (the job's working directory).
scenario_dir() {
  mkdir -p "$WORK/$1"
  cp "$WORK/sweep.json" "$WORK/$1/"
  cd "$WORK/$1"
}

# interrupted_array DIR TASK COMMAND...: in scenario DIR, the array and its chained merge; once task
# TASK's .partial holds 5 rows, COMMAND... TASK's job id. Sets ARRAY, MERGE, PARTIAL.
interrupted_array() {
  local dir=$1 task=$2
  shift 2
  scenario_dir "$dir"
  submit_with_merge 0-$((SHARDS - 1))
  say "submitted array job $ARRAY and merge job $MERGE (afterok)"
  PARTIAL=out/runs.shard-$task-of-$SHARDS.csv.partial
  wait_rows "${ARRAY}_$task" 5 "$PARTIAL"
  "$@" "${ARRAY}_$task"
  say "$* ${ARRAY}_$task at $(rows_in "$PARTIAL") of $PER_SHARD rows: $(job_field "${ARRAY}_$task" JobState)"
}

start_munge
start_slurm
export TRUSSMORPH=$TRUSSMORPH_BIN

# 10 random pairs of 20 cubes × 4 robot counts × 2 policies × 4 replicates: 320 small runs, about
# 4 s of one core per shard, long enough to interrupt a task in mid-run.
cat >"$WORK/sweep.json" <<'EOF'
{"pairs": ["random:cubes=20,count=10,seed=3"], "robots": [1, 2, 4, 8],
 "policies": ["sequential", "window"], "replicates": 4, "base_seed": 11}
EOF
RUNS=$("$TRUSSMORPH_BIN" sweep "$WORK/sweep.json" --list | tail -n +2 | wc -l)
PER_SHARD=$((RUNS / SHARDS))
"$TRUSSMORPH_BIN" sweep "$WORK/sweep.json" -o "$WORK/whole/runs.csv" -j 2 --quiet >/dev/null
say "unsharded reference: $RUNS runs in whole/runs.csv ($PER_SHARD per shard of $SHARDS)"

# The recipe: the array, the merge chained on it with afterok.
scenario_dir array
submit_with_merge 0-$((SHARDS - 1))
say "1. the recipe: submitted array job $ARRAY (--array=0-$((SHARDS - 1))) and merge job $MERGE (--dependency=afterok:$ARRAY)"
wait_completed "$ARRAY" "$MERGE"
grep -q "wrote out/runs.csv: $RUNS runs from $SHARDS parts" merge-"$MERGE".out ||
  fail "merge job $MERGE: $(cat merge-"$MERGE".out)"
for i in $(seq 0 $((SHARDS - 1))); do
  [ "$(rows_in out/runs.shard-$i-of-$SHARDS.csv)" -eq "$PER_SHARD" ] || fail "shard $i has $(rows_in out/runs.shard-$i-of-$SHARDS.csv) rows"
done
check_equal "$WORK/array/out/runs.csv"

say "2. task 1 killed in mid-run"
# Task 1 killed in mid-run: the chained merge never runs, a merge by hand refuses naming the
#  missing runs, the task resubmitted alone (with the shard count) resumes its shard.
interrupted_array kill 1 scancel --signal=KILL
wait_job "$ARRAY"
[ "$(job_field "${ARRAY}_1" JobState)" = CANCELLED ] || fail "task ${ARRAY}_1 is $(job_field "${ARRAY}_1" JobState), not CANCELLED"
[ ! -f out/runs.shard-1-of-$SHARDS.csv ] || fail "the killed task 1 finished its part anyway"
KEPT=$(rows_in "$PARTIAL")
[ "$KEPT" -lt "$PER_SHARD" ] || fail "task 1 wrote all $PER_SHARD rows before the kill"
say "task ${ARRAY}_1 CANCELLED in mid-run: $KEPT of $PER_SHARD rows in its .partial"
sleep 2
say "merge job $MERGE: $(job_field "$MERGE" JobState) ($(job_field "$MERGE" Reason))"
[ "$(job_field "$MERGE" JobState)" = PENDING ] || fail "merge job $MERGE ran although task 1 was killed"
scancel "$MERGE"
set +e
EARLY=$("$TRUSSMORPH_BIN" merge out/runs.shard-*-of-$SHARDS.csv -o out/runs.csv 2>&1)
EARLY_STATUS=$?
set -e
FIRST_MISSING=$(seq -s ', ' 1 "$SHARDS" $((1 + 9 * SHARDS)))
say "merge before task 1 finished: exit $EARLY_STATUS: $EARLY"
[ "$EARLY_STATUS" -eq 65 ] || fail "merge with shard 1 unfinished exited $EARLY_STATUS, expected 65"
echo "$EARLY" | grep -qF "$PER_SHARD of $RUNS runs missing (run_id $FIRST_MISSING, ...)" ||
  fail "merge did not name shard 1's runs as missing (expected run_id $FIRST_MISSING, ...)"
[ ! -f out/runs.csv ] || fail "the refused merge wrote out/runs.csv"
submit_with_merge 1 "$SHARDS"
say "resubmitted task 1 alone as job $ARRAY (--array=1 ... $SHARDS), merge job $MERGE (afterok:$ARRAY)"
wait_completed "$ARRAY" "$MERGE"
grep -q "wrote out/runs.shard-1-of-$SHARDS.csv: $PER_SHARD runs ($KEPT resumed)" slurm-"$ARRAY"_1.out ||
  fail "task ${ARRAY}_1 did not resume the $KEPT rows: $(tail -n 2 slurm-"$ARRAY"_1.out)"
say "task ${ARRAY}_1: $(tail -n 1 slurm-"$ARRAY"_1.out)"
check_equal "$WORK/kill/out/runs.csv"

say "3. task 2 requeued in mid-run"
# Task 2's node "fails": scontrol requeue while it runs; Slurm starts it again, it resumes, and
#  the merge chained on the array runs once the requeued task completed.
interrupted_array requeue 2 scontrol requeue
wait_completed "$ARRAY"
[ "$(job_field "${ARRAY}_2" Restarts)" = 1 ] || fail "task ${ARRAY}_2 was not restarted: Restarts=$(job_field "${ARRAY}_2" Restarts)"
wait_completed "$MERGE"
grep -qE "wrote out/runs.shard-2-of-$SHARDS.csv: $PER_SHARD runs \([1-9][0-9]* resumed\)" slurm-"$ARRAY"_2.out ||
  fail "requeued task ${ARRAY}_2 did not resume: $(tail -n 2 slurm-"$ARRAY"_2.out)"
say "task ${ARRAY}_2 after requeue (Restarts=1): $(tail -n 1 slurm-"$ARRAY"_2.out)"
check_equal "$WORK/requeue/out/runs.csv"

say "jobs, as Slurm's job completion log has them:"
awk '{ for (i = 1; i <= NF; i++) { split($i, kv, "="); f[kv[1]] = substr($i, length(kv[1]) + 2) }
       task = f["ArrayJobId"] != "" ? " (" f["ArrayJobId"] "_" f["ArrayTaskId"] ")" : ""
       print "  job " f["JobId"] task " " f["Name"] " " f["JobState"] " exit " f["ExitCode"]; delete f }' \
  "$WORK/log/jobcomp.txt"
