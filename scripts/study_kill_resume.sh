#!/usr/bin/env bash
# Kills a study with SIGKILL, again and again, and checks that it resumes with nothing lost and
# nothing run twice: each rerun finds at least every trial reported done before the kill, and
# runs exactly the rest; at the end the database holds every trial of `study --list` once.
#
#   scripts/study_kill_resume.sh BIN SPEC OUTDIR [KILLS] [THREADS]
#
# BIN: the terranav binary (run a copy when the tree may be rebuilt meanwhile: a new build id
# would make every stored trial stale); OUTDIR: a fresh output folder (its study.db is the one
# checked; kill_resume.log beside it keeps the lines printed); KILLS (default 1): how many times
# to kill, evenly spread over the trials; THREADS (default 1). The runs' own logs and the trial
# list go to a scratch folder, removed at the end. Exits 1 at the first broken promise.
set -euo pipefail
bin=$1 spec=$2 out=$3 kills=${4:-1} threads=${5:-1}
[ ! -e "$out/study.db" ] || { echo "$out/study.db exists: give a fresh folder"; exit 1; }
mkdir -p "$out"
log=$out/kill_resume.log
: >"$log"
scratch=$(mktemp -d)
trap 'kill -9 "${pid:-0}" 2>/dev/null || true; rm -rf "$scratch"' EXIT
"$bin" study "$spec" --list >"$scratch/list.tsv"
name=$(head -1 "$scratch/list.tsv" | sed -n 's/^# study \(.*\): [0-9]* trials$/\1/p')
total=$(head -1 "$scratch/list.tsv" | sed -n 's/^# study .*: \([0-9]*\) trials$/\1/p')
[ -n "$total" ] || { echo "no trial count in: $(head -1 "$scratch/list.tsv")"; exit 1; }
reported=0
# The header of a run's log, "...; S stored, R to run ...", into $stored and $to_run (false
# while the run has not written it).
parse_header() {
  local line
  line=$(grep -m1 ' stored, ' "$1" || true)
  stored=$(echo "$line" | sed -n 's/.*; \([0-9]*\) stored, \([0-9]*\) to run.*/\1/p')
  to_run=$(echo "$line" | sed -n 's/.*; \([0-9]*\) stored, \([0-9]*\) to run.*/\2/p')
  [ -n "$stored" ] && [ -n "$to_run" ]
}
# No reported trial lost, and the run takes on exactly the rest.
check_header() {
  [ "$stored" -ge "$reported" ] || { echo "lost trials: $reported reported, $stored stored"; exit 1; }
  [ $((stored + to_run)) -eq "$total" ] ||
    { echo "stored $stored + to run $to_run != $total"; exit 1; }
}
for k in $(seq 1 "$kills"); do
  target=$((total * k / (kills + 1)))
  "$bin" study "$spec" --output "$out" --threads "$threads" --no-report 2>"$scratch/run_$k.log" &
  pid=$!
  until parse_header "$scratch/run_$k.log"; do
    kill -0 "$pid" 2>/dev/null || { echo "run $k ended without a header"; exit 1; }
    sleep 0.05
  done
  check_header
  done_count() { grep -o '[0-9]*/'"$to_run"' trials' "$scratch/run_$k.log" | tail -1 | cut -d/ -f1; }
  until n=$(done_count || true); [ -n "$n" ] && [ $((stored + n)) -ge "$target" ]; do
    kill -0 "$pid" 2>/dev/null || { echo "run $k ended before it was killed"; exit 1; }
    sleep 0.05
  done
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
  reported=$((stored + $(done_count)))
  [ "$reported" -lt "$total" ] || { echo "run $k finished before the kill"; exit 1; }
  echo "kill $k: SIGKILL after $reported of $total trials reported ($stored stored at its start)" |
    tee -a "$log"
done
start=$(date +%s)
"$bin" study "$spec" --output "$out" --threads "$threads" 2>"$scratch/run_last.log"
parse_header "$scratch/run_last.log" || { echo "no resume line in run_last.log"; exit 1; }
check_header
grep "^study $name: $to_run trials in" "$scratch/run_last.log" | tee -a "$log" | grep -q . ||
  { echo "the last run did not run exactly $to_run trials"; exit 1; }
echo "resume: $stored stored, ran the other $to_run in $(($(date +%s) - start)) s" | tee -a "$log"
# Every listed trial once, and nothing else.
cut -f2 "$scratch/list.tsv" | tail -n +3 | LC_ALL=C sort >"$scratch/listed_ids.txt"
sqlite3 "$out/study.db" 'SELECT trial_id FROM trials ORDER BY trial_id' >"$scratch/stored_ids.txt"
rows=$(sqlite3 "$out/study.db" 'SELECT COUNT(*) FROM trials')
[ "$rows" -eq "$total" ] || { echo "the database holds $rows rows for $total trials"; exit 1; }
cmp -s "$scratch/listed_ids.txt" "$scratch/stored_ids.txt" ||
  { echo "the stored trial ids are not the listed ones"; exit 1; }
echo "the database holds each of the $total trials once" | tee -a "$log"
