#!/usr/bin/env bash
# Joins the shard databases of a study job array and writes its report:
#   sbatch --dependency=afterok:<array job id> scripts/slurm/study_merge.sbatch DIR N
# reads DIR/shard_0.db .. DIR/shard_<N-1>.db (every one must be there), writes DIR/study.db
# (through a temporary file, so a failed merge leaves no half-written database) and the
# report into DIR/report. The binary is found as in study_array.sbatch.
#SBATCH --job-name=terranav-study-merge
#SBATCH --ntasks=1
set -euo pipefail

if [[ $# -ne 2 || ! $2 =~ ^[1-9][0-9]*$ ]]; then
  echo "study_merge.sbatch: usage: sbatch study_merge.sbatch DIR N (N shards)" >&2
  exit 2
fi
dir=$1 shards=$2

repo=${TERRANAV_REPO:-}
if [[ -z $repo ]]; then
  command_path=$(scontrol show job "${SLURM_JOB_ID:-}" 2>/dev/null | sed -n 's/^ *Command=\([^ ]*\).*/\1/p' | head -n 1)
  [[ -n $command_path && $command_path != /* ]] && command_path=${SLURM_SUBMIT_DIR:-.}/$command_path
  if [[ -n $command_path && -f $command_path ]]; then
    repo=$(cd "$(dirname "$command_path")/../.." && pwd)
  else
    repo=${SLURM_SUBMIT_DIR:-$PWD}
  fi
fi
terranav=${TERRANAV:-build/release/src/apps/terranav}
[[ $terranav == /* ]] || terranav=$repo/$terranav
if [[ ! -x $terranav ]]; then
  echo "study_merge.sbatch: no terranav binary at $terranav (set TERRANAV)" >&2
  exit 2
fi

inputs=()
for ((i = 0; i < shards; ++i)); do
  if [[ ! -f $dir/shard_$i.db ]]; then
    echo "study_merge.sbatch: $dir/shard_$i.db is missing (shard $i of $shards)" >&2
    exit 1
  fi
  inputs+=("$dir/shard_$i.db")
done
# The databases use SQLite's write-ahead log: no stale -wal or -shm file may meet the new one.
rm -f "$dir/study.db.partial" "$dir/study.db.partial-wal" "$dir/study.db.partial-shm"
"$terranav" study merge "$dir/study.db.partial" "${inputs[@]}"
rm -f "$dir/study.db-wal" "$dir/study.db-shm"
mv -f "$dir/study.db.partial" "$dir/study.db"
"$terranav" study report "$dir/study.db" --output "$dir/report"
echo "study_merge.sbatch: $shards shards merged into $dir/study.db, report in $dir/report"
