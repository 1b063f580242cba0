#!/usr/bin/env bash
# Submits a terranav study to Slurm: a job array of SHARDS shards, then a job that waits for
# all of them (afterok), merges their databases into DIR/study.db and writes DIR/report.
#   scripts/slurm/submit_study.sh SPEC.yaml DIR SHARDS [SBATCH_OPTION...]
# SBATCH_OPTIONs (e.g. --partition=cpu --cpus-per-task=4 --time=02:00:00) go to both jobs.
# DIR must be on a file system that every node sees. Prints "array_job=<id>" and
# "merge_job=<id>"; logs go to DIR/logs. The binary is $TERRANAV, default
# build/release/src/apps/terranav (a relative path is taken in this repository).
set -euo pipefail

if [[ $# -lt 3 || ! $3 =~ ^[1-9][0-9]*$ ]]; then
  echo "submit_study.sh: usage: submit_study.sh SPEC.yaml DIR SHARDS [SBATCH_OPTION...]" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
spec=$(realpath -m -- "$1")
dir=$(realpath -m -- "$2")
shards=$3
shift 3
if [[ ! -f $spec ]]; then
  echo "submit_study.sh: no study file $spec" >&2
  exit 2
fi
terranav=${TERRANAV:-build/release/src/apps/terranav}
[[ $terranav == /* ]] || terranav=$repo/$terranav
if [[ ! -x $terranav ]]; then
  echo "submit_study.sh: no terranav binary at $terranav (set TERRANAV)" >&2
  exit 2
fi
export TERRANAV=$terranav TERRANAV_REPO=$repo

mkdir -p "$dir/logs"
array_job=$(sbatch --parsable --array="0-$((shards - 1))" --output="$dir/logs/shard_%a.out" \
  "$@" "$here/study_array.sbatch" "$spec" "$dir")
array_job=${array_job%%;*}
echo "array_job=$array_job"
merge_job=$(sbatch --parsable --dependency="afterok:$array_job" --kill-on-invalid-dep=yes \
  --output="$dir/logs/merge.out" "$@" "$here/study_merge.sbatch" "$dir" "$shards") || {
  echo "submit_study.sh: the merge job was not submitted; array job $array_job runs on" >&2
  exit 1
}
echo "merge_job=${merge_job%%;*}"
