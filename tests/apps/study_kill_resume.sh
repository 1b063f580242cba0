#!/usr/bin/env bash
# A study killed twice with SIGKILL mid-run resumes with nothing lost and nothing run twice
# (scripts/study_kill_resume.sh checks it; a 24-trial study here).
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/kill.yaml" <<'SPEC'
name: kill
seeds: 3
tasks: 4
scenarios: [scenarios/pits.yaml]
methods: {SR+: terranav_sr, ST+: terranav_st}
SPEC
bash "$here/../../scripts/study_kill_resume.sh" "$bin" "$work/kill.yaml" "$work/out" 2 1
grep -q "trials in the database: 24 of 24" "$work/out/report.md" ||
  { echo "the report does not count every trial once"; exit 1; }
