#!/usr/bin/env bash
# A study on a one-node Slurm cluster: starts munged, slurmctld and slurmd on loopback with a
# generated key and slurm.conf in a temporary folder, submits SPEC as a 2-shard job array with
# scripts/slurm/submit_study.sh (array, then the dependent merge and report job), and checks
# that the merged database equals a single-process run of the same spec row for row.
# Every daemon it starts is stopped on exit, and the folder removed.
#   slurm_study_test.sh TERRANAV SOURCE_DIR SPEC
# Exits 77 (skipped) when not run as root or when Slurm or munge is not installed.
# TERRANAV_TEST_TIME_SCALE (sanitizer builds) stretches the time limits;
# TERRANAV_SLURM_TEST_KEEP=1 keeps the folder (logs, databases) for a look.
set -euo pipefail

if [[ $# -ne 3 ]]; then
  echo "usage: slurm_study_test.sh TERRANAV SOURCE_DIR SPEC" >&2
  exit 2
fi
terranav=$(realpath -m -- "$1")
source_dir=$(realpath -m -- "$2")
spec=$(realpath -m -- "$3")
scale=${TERRANAV_TEST_TIME_SCALE:-1}
# Everything (start-up, both runs, the jobs) within this; ctest's TIMEOUT leaves room for the
# clean-up after it.
deadline=$((SECONDS + 120 * scale))

skip() {
  echo "slurm_study_test: skipped: $*"
  exit 77
}
fail() {
  echo "slurm_study_test: FAILED: $*" >&2
  exit 1
}
[[ $(id -u) -eq 0 ]] || skip "not root (munged, slurmctld and slurmd run as root here)"
for b in munged munge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$b" >/dev/null || skip "no $b on PATH (packages slurmctld slurmd slurm-client munge: scripts/install-deps.sh)"
done
command -v sqlite3 >/dev/null || fail "no sqlite3 (package sqlite3: scripts/install-deps.sh)"
[[ -x $terranav ]] || fail "no terranav binary at $terranav"
[[ -f $spec ]] || fail "no study file $spec"

# Slurm's commands read these; a caller's (a CI job under Slurm) must not reach this cluster.
mapfile -t inherited < <(compgen -v | grep -E '^(SLURM|SBATCH|SALLOC|SRUN|SQUEUE|SINFO)_' || true)
[[ ${#inherited[@]} -eq 0 ]] || unset "${inherited[@]}"

work=$(mktemp -d "${TMPDIR:-/tmp}/terranav-slurm.XXXXXX")
echo $$ >"$work/owner.pid"
# Every process started here (the daemons, slurmstepd, the jobs) carries this variable, so the
# clean-up finds exactly those even when they have left this shell's process tree.
tag=TERRANAV_SLURM_TEST_RUN=$work
munged_pid='' ctld_pid='' slurmd_pid=''
say() { echo "slurm_study_test: $*"; }

stop_pid() {  # stop_pid PID: TERM, then KILL after 5 s
  local pid=$1 i
  kill -TERM "$pid" 2>/dev/null || return 0
  for ((i = 0; i < 50; ++i)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}

tagged() {  # "<pid> <run folder>" for each process that carries TERRANAV_SLURM_TEST_RUN
  local env_file pid run
  for env_file in /proc/[0-9]*/environ; do
    pid=${env_file#/proc/}
    pid=${pid%/environ}
    [[ $pid == "$$" || $pid == "$BASHPID" ]] && continue
    run=$({ tr '\0' '\n' <"$env_file"; } 2>/dev/null | sed -n 's/^TERRANAV_SLURM_TEST_RUN=//p') || continue
    [[ -n $run ]] && echo "$pid $run"
  done
  return 0
}
tagged_pids() {  # the processes of this run
  local pid run
  while read -r pid run; do [[ $run == "$work" ]] && echo "$pid"; done < <(tagged)
  return 0
}
run_alive() {  # run_alive FOLDER: the test that made FOLDER still runs
  local owner
  owner=$(cat "$1/owner.pid" 2>/dev/null) || return 1
  [[ -n $owner ]] && grep -qa slurm_study_test "/proc/$owner/cmdline" 2>/dev/null
}

# A run killed outright (SIGKILL, as at ctest's TIMEOUT) could not clean up, and slurmstepd
# and its jobs outlive their daemons: that run's processes and folder go now.
stale=()
while read -r pid run; do
  if [[ $run != "$work" ]] && ! run_alive "$run"; then stale+=("$pid"); fi
done < <(tagged)
if [[ ${#stale[@]} -gt 0 ]]; then
  say "stopping ${#stale[@]} processes left by an earlier run: ${stale[*]}"
  kill -KILL "${stale[@]}" 2>/dev/null || true
fi
for run in "${TMPDIR:-/tmp}"/terranav-slurm.*; do
  if [[ $run != "$work" && -f $run/owner.pid ]] && ! run_alive "$run"; then rm -rf "$run"; fi
done

cleanup() {
  local rc=$? pid i left=()
  trap - EXIT INT TERM
  set +e
  if [[ -n $ctld_pid ]] && kill -0 "$ctld_pid" 2>/dev/null; then
    if [[ -n $(squeue -h -o %i 2>/dev/null) ]]; then
      scancel --quiet --user=root 2>/dev/null
      for ((i = 0; i < 50; ++i)); do
        [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
        sleep 0.2
      done
    fi
  fi
  if [[ $rc -ne 0 && $rc -ne 77 ]]; then
    for log in "$work"/log/* "$work"/study/logs/*.out; do
      [[ -f $log ]] || continue
      echo "---- $(basename "$log") (last 30 lines)"
      tail -n 30 "$log"
    done
  fi
  # Daemons in reverse order of start: slurmd, slurmctld, munged.
  for pid in $slurmd_pid $ctld_pid $munged_pid; do stop_pid "$pid"; done
  mapfile -t left < <(tagged_pids)
  if [[ ${#left[@]} -gt 0 ]]; then
    say "killing left-over processes of this cluster: ${left[*]}"
    kill -KILL "${left[@]}" 2>/dev/null
    sleep 0.2
  fi
  mapfile -t left < <(tagged_pids)
  if [[ ${#left[@]} -gt 0 ]]; then
    echo "slurm_study_test: processes of this cluster still running: ${left[*]}" >&2
    [[ $rc -eq 0 ]] && rc=1
  fi
  if [[ ${TERRANAV_SLURM_TEST_KEEP:-0} == 1 ]]; then
    rm -f "$work/owner.pid"  # a later run removes only folders that still name their owner
    say "kept $work"
  else
    rm -rf "$work"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

wait_for() {  # wait_for SECONDS WHAT COMMAND...: polls COMMAND until it succeeds
  local seconds=$1 what=$2 until_s
  shift 2
  until_s=$((SECONDS + seconds))
  ((until_s < deadline)) || until_s=$deadline
  until "$@"; do
    ((SECONDS < until_s)) || fail "$what: not within $((seconds < deadline - SECONDS ? seconds : deadline - SECONDS)) s"
    sleep 0.5
  done
}

# Two free TCP ports next to each other, for slurmctld and slurmd.
listening_ports() {
  local sl local_address rest
  for f in /proc/net/tcp /proc/net/tcp6; do
    [[ -r $f ]] || continue
    while read -r sl local_address rest; do
      [[ $sl == sl ]] && continue
      [[ $rest == *" 0A "* || $rest == "0A "* ]] || continue
      echo $((16#${local_address##*:}))
    done <"$f"
  done
}
used=" $(listening_ports | tr '\n' ' ') "
ctld_port=
for ((try = 0; try < 100; ++try)); do
  p=$((20000 + (RANDOM % 20000) * 2))
  if [[ $used != *" $p "* && $used != *" $((p + 1)) "* ]]; then
    ctld_port=$p
    break
  fi
done
[[ -n $ctld_port ]] || fail "no two free TCP ports found"
slurmd_port=$((ctld_port + 1))

mkdir -p "$work"/{munge,state,spool,run,log,study,single}

# munged with its own key and socket.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
env "$tag" munged --foreground --force --socket="$socket" --key-file="$work/munge/munge.key" \
  --log-file="$work/log/munged.log" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/munged.seed" >>"$work/log/munged.out" 2>&1 &
munged_pid=$!
munge_works() { munge --no-input --socket="$socket" 2>/dev/null | unmunge --socket="$socket" >/dev/null 2>&1; }
wait_for $((10 * scale)) "munged answering on $socket" munge_works

# slurm.conf for one node (this machine's CPUs and memory) and one partition.
hardware=$(slurmd -C | head -n 1)
cpus=$(sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' <<<"$hardware")
memory_mb=$(sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p' <<<"$hardware")
[[ -n $cpus && -n $memory_mb ]] || fail "slurmd -C gave no CPUs or RealMemory: $hardware"
cat >"$work/slurm.conf" <<EOF
ClusterName=terranavtest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$work/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
KillWait=2
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
: >"$work/plugstack.conf"
export SLURM_CONF=$work/slurm.conf

env "$tag" slurmctld -D -f "$SLURM_CONF" >>"$work/log/slurmctld.out" 2>&1 &
ctld_pid=$!
ctld_up() {
  kill -0 "$ctld_pid" 2>/dev/null || fail "slurmctld exited: $(tail -n 5 "$work/log/slurmctld.log" "$work/log/slurmctld.out" 2>/dev/null)"
  scontrol ping 2>/dev/null | grep -q UP
}
wait_for $((20 * scale)) "slurmctld answering on port $ctld_port" ctld_up

env "$tag" slurmd -D -N localhost -f "$SLURM_CONF" >>"$work/log/slurmd.out" 2>&1 &
slurmd_pid=$!
node_idle() {
  kill -0 "$slurmd_pid" 2>/dev/null || fail "slurmd exited: $(tail -n 5 "$work/log/slurmd.log" "$work/log/slurmd.out" 2>/dev/null)"
  local state
  state=$(sinfo -h -N -n localhost -o %T 2>/dev/null)
  case $state in
    idle) return 0 ;;
    *drain* | *invalid* | *fail*) fail "node localhost is $state: $(sinfo -h -R 2>/dev/null)" ;;
  esac
  return 1
}
wait_for $((30 * scale)) "node localhost idle (sinfo)" node_idle
say "cluster up: slurmctld on port $ctld_port, slurmd on $slurmd_port, node localhost with $cpus CPUs, ${memory_mb} MB"

# The same study in one process, as the reference.
cd "$work"
start=$SECONDS
timeout $((deadline - SECONDS)) "$terranav" study "$spec" --output "$work/single" --db "$work/single.db" \
  --threads 2 --source-dir "$source_dir" --no-report >"$work/log/single.out" 2>&1 || fail "single-process study failed (exit code $?): $(tail -n 20 "$work/log/single.out")"
say "single-process run: $((SECONDS - start)) s"

# The array (2 shards, one CPU each) and the merge-and-report job that waits for it.
start=$SECONDS
submitted=$(env "$tag" TERRANAV="$terranav" "$source_dir/scripts/slurm/submit_study.sh" "$spec" \
  "$work/study" 2 --cpus-per-task=1 --time=$((10 * scale))) || fail "submit_study.sh failed: $submitted"
array_job=$(sed -n 's/^array_job=//p' <<<"$submitted")
merge_job=$(sed -n 's/^merge_job=//p' <<<"$submitted")
[[ $array_job =~ ^[0-9]+$ && $merge_job =~ ^[0-9]+$ ]] || fail "submit_study.sh printed no job ids: $submitted"
say "submitted array job $array_job and merge job $merge_job"
jobs_done() {
  local queued
  kill -0 "$ctld_pid" 2>/dev/null || fail "slurmctld exited while the jobs ran"
  queued=$(squeue -h -o %i 2>/dev/null) || return 1
  [[ -z $queued ]]
}
wait_for $((100 * scale)) "jobs $array_job (array) and $merge_job (merge) finished" jobs_done
job_states() {  # one "<job>[_<array task>]=<state>" per job or array task
  scontrol -o show job "$1" | sed -E -n \
    -e 's/^JobId=[0-9]+ ArrayJobId=([0-9]+) ArrayTaskId=([0-9]+) .* JobState=([A-Z_]+) .*/\1_\2=\3/p' \
    -e 't' -e 's/^JobId=([0-9]+) .* JobState=([A-Z_]+) .*/\1=\2/p'
}
states=$(job_states "$array_job"; job_states "$merge_job")
say "job states: ${states//$'\n'/ } ($((SECONDS - start)) s)"
[[ $(grep -c '=COMPLETED$' <<<"$states") -eq 3 ]] ||
  fail "expected 2 array tasks and the merge job COMPLETED, got: ${states//$'\n'/ }"

# Each shard ran a part of the trials; the merge equals the single-process run row for row.
query="SELECT trial_id, status, reached, safe, steps, path_length_m, sim_time_s FROM trials ORDER BY trial_id"
for i in 0 1; do
  rows=$(sqlite3 -batch "$work/study/shard_$i.db" "SELECT count(*) FROM trials") || fail "shard_$i.db unreadable"
  [[ $rows -gt 0 ]] || fail "shard $i ran no trials"
  say "shard $i: $rows trials"
done
sqlite3 -batch "$work/single.db" "$query" >"$work/single.txt"
sqlite3 -batch "$work/study/study.db" "$query" >"$work/merged.txt"
[[ -s $work/single.txt ]] || fail "the single-process database has no trials"
if ! diff -u "$work/single.txt" "$work/merged.txt" >"$work/diff.txt"; then
  head -n 40 "$work/diff.txt" >&2
  fail "merged database differs from the single-process one"
fi
[[ -n $(ls -A "$work/study/report" 2>/dev/null) ]] || fail "the merge job wrote no report in study/report"
say "merged database equals the single-process run ($(wc -l <"$work/single.txt") trials); report written"
say "passed"
