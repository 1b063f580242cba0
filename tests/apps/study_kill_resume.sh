#!/usr/bin/env bash
# A study killed with SIGKILL mid-run resumes with nothing lost and nothing run twice: the
# second run finds at least every trial the first reported done, runs exactly the rest, and the
# database ends with every trial once.
set -euo pipefail
bin=$1
work=$(mktemp -d)
trap 'kill -9 "${pid:-0}" 2>/dev/null || true; rm -rf "$work"' EXIT
cat >"$work/kill.yaml" <<'SPEC'
name: kill
seeds: 3
tasks: 4
scenarios: [scenarios/pits.yaml]
methods: {SR+: terranav_sr, ST+: terranav_st}
SPEC
total=24
"$bin" study "$work/kill.yaml" --output "$work/out" --threads 1 --no-report 2>"$work/first.log" &
pid=$!
done_count() { grep -o '[0-9]*/'"$total"' trials' "$work/first.log" | tail -1 | cut -d/ -f1; }
for _ in $(seq 1 600); do
  n=$(done_count || true)
  if [ -n "$n" ] && [ "$n" -ge 3 ]; then break; fi
  if ! kill -0 "$pid" 2>/dev/null; then echo "the first run ended before it was killed"; exit 1; fi
  sleep 0.1
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
reported=$(done_count)
[ "$reported" -lt "$total" ] || { echo "the first run finished before the kill"; exit 1; }
"$bin" study "$work/kill.yaml" --output "$work/out" --threads 1 2>"$work/second.log"
head -1 "$work/second.log"
line=$(head -1 "$work/second.log")
stored=$(echo "$line" | sed -n 's/.*; \([0-9]*\) stored, \([0-9]*\) to run.*/\1/p')
to_run=$(echo "$line" | sed -n 's/.*; \([0-9]*\) stored, \([0-9]*\) to run.*/\2/p')
[ -n "$stored" ] && [ -n "$to_run" ] || { echo "no resume line: $line"; exit 1; }
[ "$stored" -ge "$reported" ] || { echo "lost trials: $reported reported, $stored stored"; exit 1; }
[ $((stored + to_run)) -eq "$total" ] || { echo "stored $stored + to run $to_run != $total"; exit 1; }
grep -q "^study kill: $to_run trials in" "$work/second.log" ||
  { echo "the second run did not run exactly $to_run trials"; cat "$work/second.log"; exit 1; }
grep -q "trials in the database: $total of $total" "$work/out/report.md" ||
  { echo "the database does not hold every trial once"; exit 1; }
echo "killed after $reported reported trials; resumed with $stored stored, ran $to_run"
