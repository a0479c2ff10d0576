#!/usr/bin/env bash
# A sweep on a real single-node Slurm and with GNU parallel, each with one shard killed mid-job, gives
# byte-identical datasets and index.json to the same sweep run in one process (docs/sweeps.md, "Tested
# on a real Slurm").
#
#   tests/apps/sweep_slurm_test.sh SOFTBENCH SOURCE_DIR      (ctest: sweep_slurm, labels sweep;slurm)
#
# 1. Serial: `softbench generate --sweep` of 4 jobs (2 scenes x 2 seeds, 20 frames at 160x120) into A,
#    then `softbench sweep-merge A`.
# 2. Slurm: starts munged, slurmctld and slurmd of a private one-node cluster (config, key, state,
#    spool and logs in a temporary folder, free ports), runs the sweep into B with scripts/sweep-slurm
#    (an array job of 2 tasks and the merge job, afterany on the array), SIGKILLs task 1's softbench
#    once it has written frames of a job, waits until Slurm has the task FAILED (exit code 137),
#    requeues it with `scontrol requeue` (the same job, Restarts=1, no new submission) and waits for
#    the merge job. Task 0 is suspended from the kill to the requeue, so that the array cannot end
#    (and the merge start) in between. The requeue is checked in Slurm's records (Restarts=1,
#    slurmctld.log, the job completion records FAILED, PENDING, COMPLETED of one job id, the task's
#    log with both runs), and the killed job was continued, not redone (its first frame is the file
#    the killed run wrote).
# 3. GNU parallel (while the requeued task waits to start again): `parallel -j2 softbench generate
#    --sweep --shard {}/2` into C, shard 1 SIGKILLed the same way, rerun with --resume (continued, as
#    above), then merged.
# A, B and C must hold the same files with the same bytes; B's logs/ (the tasks' Slurm output, only
# B has it) is the one thing left out. Any difference fails the test, naming the files.
#
# Exit code 77 (ctest SKIP_RETURN_CODE) when not root or when munge, Slurm or GNU parallel are not
# installed (scripts/install-deps installs them). Every daemon and process the test starts is stopped
# on exit, failure or not; the scratch folder is removed when the test passes, kept when it fails.
set -euo pipefail
export PATH=$PATH:/usr/sbin:/sbin
export LC_ALL=C
skip=77
say() { printf 'sweep_slurm_test: %s\n' "$*"; }
fail() { printf 'sweep_slurm_test: FAIL: %s\n' "$*" >&2; exit 1; }
t0=$(date +%s%N)
elapsed() { local d=$((($(date +%s%N) - t0) / 100000000)); printf '%d.%d s' $((d / 10)) $((d % 10)); }

if [ $# -ne 2 ]; then
  echo "usage: $0 SOFTBENCH SOURCE_DIR" >&2
  exit 2
fi
softbench=$(realpath "$1")
src=$(realpath "$2")
[ -x "$softbench" ] || fail "$1: not an executable"
[ "$(id -u)" = 0 ] || { say "SKIP: not root (the test starts munged, slurmctld and slurmd itself)"; exit $skip; }
missing=()
for c in munged mungekey munge unmunge slurmctld slurmd slurmstepd sbatch scontrol squeue sinfo parallel; do
  command -v "$c" > /dev/null || missing+=("$c")
done
if ((${#missing[@]})); then
  say "SKIP: not installed: ${missing[*]} (Debian: munge slurmctld slurmd slurm-client parallel; scripts/install-deps)"
  exit $skip
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/softbench-slurm-test.XXXXXX")
chmod 755 "$tmp"  # munged wants every folder above its socket to be searchable by all
mkdir "$tmp/log"
# Every process this test starts, and theirs (the daemons, slurmstepd, the jobs, parallel), inherits
# this variable; the clean-up looks for it to find any left behind.
export SOFTBENCH_SWEEP_SLURM_TEST=$tmp
# All three runs read the scenes and models of this source tree.
export SOFTBENCH_SCENES=$src/scenes SOFTBENCH_MODELS=$src/models
unset SLURM_CONF SLURM_JOB_ID SLURM_ARRAY_JOB_ID SLURM_ARRAY_TASK_ID

# --- clean-up: jobs, parallel, then the daemons in reverse order, then anything left ------------------
munged_pid='' ctld_pid='' slurmd_pid='' parallel_pid='' serial_pid=''
stop_pid() {  # PID NAME: SIGTERM, up to 10 s, then SIGKILL; reaps it (a child of this shell)
  local pid=$1 i state
  [ -n "$pid" ] || return 0
  kill -TERM "$pid" 2> /dev/null || { wait "$pid" 2> /dev/null; return 0; }
  for ((i = 0; i < 100; i++)); do
    state=$(awk '{print $3}' "/proc/$pid/stat" 2> /dev/null) || break
    [ "$state" = Z ] && break
    sleep 0.1
  done
  if [ -e "/proc/$pid" ] && [ "$(awk '{print $3}' "/proc/$pid/stat" 2> /dev/null)" != Z ]; then
    say "$2 (pid $pid) did not stop on SIGTERM in 10 s: SIGKILL"
    kill -KILL "$pid" 2> /dev/null
  fi
  wait "$pid" 2> /dev/null || true
}
marked_pids() {  # processes (not this shell) whose environment holds SOFTBENCH_SWEEP_SLURM_TEST=$tmp
  local p pid e
  for p in /proc/[0-9]*; do
    pid=${p#/proc/}
    [ "$pid" = $$ ] || [ "$pid" = "$BASHPID" ] && continue
    while IFS= read -r -d '' e; do
      [ "$e" = "SOFTBENCH_SWEEP_SLURM_TEST=$tmp" ] && { echo "$pid"; break; }
    done 2> /dev/null < "$p/environ" || true
  done
}
cleanup() {
  local rc=$? i pids pid comm
  set +e
  if [ -n "$ctld_pid" ] && kill -0 "$ctld_pid" 2> /dev/null; then
    if [ -n "$(squeue -h -o %A 2> /dev/null)" ]; then
      squeue -h -o %A | xargs -r scancel --full 2> /dev/null
      for ((i = 0; i < 150; i++)); do [ -z "$(squeue -h -o %A 2> /dev/null)" ] && break; sleep 0.1; done
    fi
  fi
  stop_pid "$serial_pid" "serial run"
  # GNU parallel waits for its running commands at a first SIGTERM and stops them at a second.
  [ -n "$parallel_pid" ] && kill -TERM "$parallel_pid" 2> /dev/null && sleep 0.2
  stop_pid "$parallel_pid" parallel
  stop_pid "$slurmd_pid" slurmd
  stop_pid "$ctld_pid" slurmctld
  stop_pid "$munged_pid" munged
  # slurmstepd and the job steps outlive slurmd; nothing should be left, but wait for stragglers a
  # little and then kill what remains, by pid.
  for ((i = 0; i < 50; i++)); do pids=$(marked_pids); [ -z "$pids" ] && break; sleep 0.1; done
  for pid in $pids; do
    comm=$(cat "/proc/$pid/comm" 2> /dev/null) || continue
    say "left behind: pid $pid ($comm): SIGKILL"
    kill -KILL "$pid" 2> /dev/null
  done
  if [ "$rc" = 0 ]; then
    rm -rf "$tmp"
  else
    say "kept $tmp for a look (logs in $tmp/log, B/logs)"
    for f in "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log "$tmp"/B/logs/*.log "$tmp"/log/parallel.log; do
      [ -f "$f" ] && { echo "--- tail of $f"; tail -n 15 "$f"; }
    done
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- helpers -------------------------------------------------------------------------------------------
frames=20
sweep=$tmp/sweep.json
cat > "$sweep" << EOF
{"scenes": ["round_ball", "yellow_sponge"], "force_levels": [1], "lighting_drift": [0], "seeds": [1, 2],
 "frames": $frames, "size": "160x120"}
EOF
# Jobs 0..3 (docs/sweeps.md: scenes outermost, seeds innermost); shard 1 of 2 runs jobs 1 and 3.
shard1_jobs=(round_ball_f1_l0_s2 yellow_sponge_f1_l0_s2)

# wait_for_frames OUT: until a staging folder of one of shard 1's jobs holds at least 3 frames; prints
# the job's name. Two jobs, so a job finished between two looks still leaves the next one to catch.
wait_for_frames() {
  local out=$1 i name f
  shopt -s nullglob
  for ((i = 0; i < 6000; i++)); do
    for name in "${shard1_jobs[@]}"; do
      f=("$out/.$name.partial/frames/"*.png)
      if ((${#f[@]} >= 3)); then echo "$name"; return 0; fi
    done
    sleep 0.01
  done
  return 1
}
# find_softbench TEXT LIST [ARG...]: up to 30 s, until one of the pids that LIST ARG... prints is a
# softbench process whose command line (arguments joined by spaces) holds TEXT (empty: any); prints its
# pid, nothing when there was none.
find_softbench() {
  local text=$1 i pid comm
  shift
  for ((i = 0; i < 600; i++)); do
    for pid in $("$@"); do
      read -r comm 2> /dev/null < "/proc/$pid/comm" && [ "$comm" = softbench ] || continue
      [[ "$(tr '\0' ' ' 2> /dev/null < "/proc/$pid/cmdline")" == *"$text"* ]] && { echo "$pid"; return 0; }
    done
    sleep 0.05
  done
  return 0
}
slurm_task_pids() { scontrol listpids "$1" 2> /dev/null | awk 'NR > 1 {print $1}'; }  # JOB
all_pids() { local p; for p in /proc/[0-9]*; do echo "${p#/proc/}"; done; }
# check_killed OUT NAME WHO: after the SIGKILL, the job's staging folder is there, part-written; notes
# the inode of its first frame for check_resumed.
declare -A killed_job killed_inode
check_killed() {
  local f
  shopt -s nullglob
  f=("$1/.$2.partial/frames/"*.png)
  ((${#f[@]} >= 3 && ${#f[@]} < frames)) ||
    fail "$3: expected job $2 interrupted part-way, its staging folder holds ${#f[@]} of $frames frames"
  [ ! -e "$1/$2" ] || fail "$3: job $2 is complete although its shard was killed in it"
  killed_job[$1]=$2
  killed_inode[$1]=$(stat -c %i "$1/.$2.partial/frames/000000.png")
  say "$3: SIGKILL with ${#f[@]} of $frames frames of job $2 written"
}
# check_resumed OUT WHO: the killed job was continued, not redone: its first frame is the very file
# the killed run wrote (same inode; the staging folder becomes the dataset folder).
check_resumed() {
  local job=${killed_job[$1]} inode
  inode=$(stat -c %i "$1/$job/frames/000000.png")
  [ "$inode" = "${killed_inode[$1]}" ] ||
    fail "$2: job $job was redone from frame 0 rather than resumed (frame 0: inode $inode, before ${killed_inode[$1]})"
}
# same_tree REF OTHER LABEL [TOP-LEVEL NAMES LEFT OUT OF OTHER]: the same entries (type and path,
# hidden ones included) and every file the same bytes.
same_tree() {
  local ref=$1 other=$2 label=$3 prune=() name differ=() rel
  shift 3
  for name in "$@"; do prune+=(-path "./$name" -prune -o); done
  (cd "$ref" && find . -mindepth 1 -printf '%y %P\n' | sort) > "$tmp/list.ref"
  (cd "$other" && find . -mindepth 1 "${prune[@]}" -printf '%y %P\n' | sort) > "$tmp/list.other"
  if ! diff "$tmp/list.ref" "$tmp/list.other" > "$tmp/list.diff"; then
    fail "$label: not the same files as the serial run (< serial, > $label):
$(head -n 20 "$tmp/list.diff")"
  fi
  while read -r type rel; do
    [ "$type" = f ] || continue
    cmp -s "$ref/$rel" "$other/$rel" || differ+=("$rel")
  done < "$tmp/list.ref"
  ((${#differ[@]} == 0)) || fail "$label: ${#differ[@]} of $(grep -c "^f" "$tmp/list.ref") files differ from the serial run: ${differ[*]:0:10}"
  say "$label: $(grep -c '^f' "$tmp/list.ref") files, all byte-identical to the serial run"
}
job_field() {  # JOB FIELD: one field of `scontrol show job`
  { scontrol show job "$1" 2> /dev/null || true; } | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1
}
wait_state() {  # JOB SECONDS STATE...: until the job is in one of the states; fails otherwise
  local job=$1 seconds=$2 i state
  shift 2
  for ((i = 0; i < seconds * 20; i++)); do
    state=$(job_field "$job" JobState)
    for s in "$@"; do [ "$state" = "$s" ] && return 0; done
    sleep 0.05
  done
  fail "Slurm job $job: $state after $seconds s, expected $*"
}

# --- 1. serial -----------------------------------------------------------------------------------------
# In the background, while the Slurm cluster starts and runs; waited for before the first comparison.
A=$tmp/A B=$tmp/B C=$tmp/C
("$softbench" generate --quiet --sweep "$sweep" --out "$A" && "$softbench" sweep-merge "$A") > "$tmp/log/serial.log" 2>&1 &
serial_pid=$!
serial_done() {
  local rc=0
  wait "$serial_pid" || rc=$?
  serial_pid=''
  [ "$rc" = 0 ] || fail "serial run (generate --sweep, sweep-merge): exit code $rc: $(cat "$tmp/log/serial.log")"
  for name in "${shard1_jobs[@]}"; do [ -f "$A/$name/dataset.json" ] || fail "serial run: no job $name"; done
  say "serial: 4 jobs and index.json, $(elapsed)"
}

# --- 2. Slurm ------------------------------------------------------------------------------------------
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 755 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key"
munged --foreground --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/log/munged.log" \
  > "$tmp/log/munged.out" 2>&1 &
munged_pid=$!
for ((i = 0; i < 100; i++)); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
munge -n -S "$tmp/munge/munge.socket" | unmunge -S "$tmp/munge/munge.socket" > /dev/null ||
  fail "munged does not answer: $(cat "$tmp/log/munged.out" "$tmp/log/munged.log")"

# Two free TCP ports (nothing listening) for slurmctld and slurmd, away from the usual 6817/6818 and
# below Linux's ephemeral ports (32768 and up).
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
for ((i = 0; i < 20; i++)); do
  port=$((20000 + RANDOM % 12000))
  port_free "$port" && port_free $((port + 1)) && break
done
# This machine as one node: its name, CPUs and memory as slurmd sees them.
node_line=$(slurmd -C | head -n 1)
node=$(sed -n 's/^NodeName=\([^ ]*\).*/\1/p' <<< "$node_line")
[ -n "$node" ] || fail "slurmd -C: $node_line"
export SLURM_CONF=$tmp/slurm.conf
# JobRequeue=0 (the site default of many clusters) so that the requeue below works only because
# scripts/sweep-slurm submits with --requeue. cred_expire=5 (the minimum; default 120): a requeued job
# waits cred_expire + 1 s before it may start again. KillWait=5: scancel at clean-up is quick.
cat > "$SLURM_CONF" << EOF
ClusterName=softbench-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket,cred_expire=5
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1,bf_interval=1
ReturnToService=2
JobRequeue=0
KillWait=5
MpiDefault=none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc=$tmp/log/jobcomp.txt
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=softbench Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" > "$tmp/log/slurmctld.out" 2>&1 &
ctld_pid=$!
slurmd -D -f "$SLURM_CONF" -N "$node" > "$tmp/log/slurmd.out" 2>&1 &
slurmd_pid=$!
for ((i = 0; i < 300; i++)); do
  [ "$(sinfo -h -n "$node" -o %T 2> /dev/null)" = idle ] && break
  kill -0 "$ctld_pid" 2> /dev/null || fail "slurmctld exited: $(tail -n 5 "$tmp/log/slurmctld.out")"
  kill -0 "$slurmd_pid" 2> /dev/null || fail "slurmd exited: $(tail -n 5 "$tmp/log/slurmd.out")"
  sleep 0.1
done
[ "$(sinfo -h -n "$node" -o %T)" = idle ] || fail "node $node not idle after 30 s: $(sinfo -h -n "$node" -o '%T %E')"
say "Slurm $(sinfo -V | cut -d' ' -f2): slurmctld and slurmd up, node $node ($node_line), ports $port, $((port + 1)), $(elapsed)"

submitted=$(SOFTBENCH=$softbench "$src/scripts/sweep-slurm" "$sweep" "$B" 2) || fail "scripts/sweep-slurm: $submitted"
array=$(sed -n 's/.*as array job \([0-9]*\) .*/\1/p' <<< "$submitted")
merge=$(sed -n 's/.*the merge as job \([0-9]*\).*/\1/p' <<< "$submitted")
[ -n "$array" ] && [ -n "$merge" ] || fail "scripts/sweep-slurm printed no job ids: $submitted"
say "submitted: array job $array (tasks ${array}_0, ${array}_1) and merge job $merge"
[ "$(job_field "$merge" Dependency)" = "afterany:${array}_*(unfulfilled)" ] ||
  fail "merge job $merge: Dependency=$(job_field "$merge" Dependency), expected afterany on array $array"

# Task 1's softbench (one process runs all of its shard's jobs), found through Slurm's own pid list.
wait_state "${array}_1" 60 RUNNING
task1=$(job_field "${array}_1" JobId)  # the task's own job id
victim=$(find_softbench '' slurm_task_pids "$task1")
[ -n "$victim" ] || fail "task ${array}_1: no softbench process in scontrol listpids $task1"
job=$(wait_for_frames "$B") || fail "task ${array}_1 wrote no frames in 60 s"
kill -KILL "$victim"
# Task 0 is suspended (SIGSTOP, scontrol suspend) while task 1 is failed and requeued: if it finished in
# between, the array would be over for a moment and the merge job (afterany) would start too early.
scontrol suspend "${array}_0" || fail "scontrol suspend ${array}_0: task 0 is no longer running"
check_killed "$B" "$job" "Slurm task ${array}_1"
wait_state "${array}_1" 30 FAILED
[ "$(job_field "${array}_1" ExitCode)" = 137:0 ] || fail "task ${array}_1: ExitCode=$(job_field "${array}_1" ExitCode), expected 137:0 (SIGKILL)"
[ "$(job_field "$merge" JobState)" = PENDING ] || fail "merge job $merge started while task ${array}_0 is suspended"
scontrol requeue "${array}_1" || fail "scontrol requeue ${array}_1 refused"
[ "$(job_field "${array}_1" JobState)" = PENDING ] && [ "$(job_field "${array}_1" Restarts)" = 1 ] ||
  fail "task ${array}_1 after requeue: JobState=$(job_field "${array}_1" JobState) Restarts=$(job_field "${array}_1" Restarts)"
[ "$(job_field "${array}_1" JobId)" = "$task1" ] || fail "task ${array}_1 has a new job id after the requeue"
say "Slurm task ${array}_1 (job $task1): FAILED with exit code 137, requeued: PENDING, Restarts=1, eligible $(job_field "${array}_1" EligibleTime), $(elapsed)"
scontrol resume "${array}_0"

# --- 3. GNU parallel, meanwhile (the requeued task may start only cred_expire + 1 s after the requeue) --
parallel -j2 "$softbench" generate --quiet --sweep "$sweep" --shard {}/2 --out "$C" ::: 0 1 > "$tmp/log/parallel.log" 2>&1 &
parallel_pid=$!
victim=$(find_softbench " --shard 1/2 --out $C " all_pids)
[ -n "$victim" ] || fail "parallel: no softbench process of shard 1/2"
job=$(wait_for_frames "$C") || fail "parallel: shard 1 wrote no frames in 60 s"
kill -KILL "$victim"
check_killed "$C" "$job" "parallel shard 1/2"
rc=0
wait "$parallel_pid" || rc=$?
parallel_pid=
[ "$rc" = 1 ] || fail "parallel exited with $rc, expected 1 (one shard failed): $(cat "$tmp/log/parallel.log")"
"$softbench" generate --quiet --sweep "$sweep" --shard 1/2 --out "$C" --resume > "$tmp/log/resume.log" 2>&1 ||
  fail "--resume of shard 1/2: $(cat "$tmp/log/resume.log")"
say "parallel: shard 1/2 rerun with --resume: $(cat "$tmp/log/resume.log")"
check_resumed "$C" "parallel"
"$softbench" sweep-merge "$C" > "$tmp/log/merge-C.log" 2>&1 || fail "sweep-merge C: $(cat "$tmp/log/merge-C.log")"
serial_done
same_tree "$A" "$C" "parallel"
say "parallel: $(elapsed)"

# --- 2. Slurm, continued: the merge job ------------------------------------------------------------
wait_state "$merge" 120 COMPLETED FAILED CANCELLED TIMEOUT NODE_FAIL OUT_OF_MEMORY
[ "$(job_field "$merge" JobState)" = COMPLETED ] || fail "merge job $merge: $(job_field "$merge" JobState): $(cat "$B/logs/merge.log")"
for t in 0 1; do
  [ "$(job_field "${array}_$t" JobState)" = COMPLETED ] || fail "task ${array}_$t: $(job_field "${array}_$t" JobState)"
done
# The requeue as Slurm recorded it: the controller's log, the job completion records of task 1 (the
# failed run, the requeue, the finished run: one job id), its restart count and its log (two runs, the
# second resuming the killed job).
grep -q "Requeuing JobId=${array}_1($task1)" "$tmp/log/slurmctld.log" || fail "slurmctld.log: no 'Requeuing JobId=${array}_1($task1)'"
states=$({ grep "^JobId=$task1 " "$tmp/log/jobcomp.txt" || true; } | sed -n 's/.* JobState=\([A-Z_]*\) .*/\1/p' | paste -sd ' ')
[ "$states" = "FAILED PENDING COMPLETED" ] || fail "job completion records of job $task1: '$states', expected FAILED PENDING COMPLETED"
[ "$(job_field "${array}_1" Restarts)" = 1 ] || fail "task ${array}_1: Restarts=$(job_field "${array}_1" Restarts)"
log1=$B/logs/shard-1.log
[ "$(grep -c "^== shard 1/2: job ${array}_1 ($task1), restart 0," "$log1")" = 1 ] &&
  [ "$(grep -c "^== shard 1/2: job ${array}_1 ($task1), restart 1," "$log1")" = 1 ] ||
  fail "$log1: expected one run with restart 0 and one with restart 1: $(cat "$log1")"
say "Slurm: merge job $merge COMPLETED; task ${array}_1 ran twice (restart 0 and 1; jobcomp: $states), $(elapsed)"
sed 's/^/  shard-1.log: /' "$log1"
check_resumed "$B" "Slurm task ${array}_1"
same_tree "$A" "$B" "Slurm" logs

say "PASS: Slurm (task killed and requeued) and GNU parallel (shard killed and resumed) give the serial run's bytes, $(elapsed)"
