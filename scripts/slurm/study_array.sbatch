#!/usr/bin/env bash
# One shard of a terranav study per task of a Slurm job array:
#   sbatch --array=0-(N-1) scripts/slurm/study_array.sbatch SPEC.yaml DIR [STUDY_OPTION...]
# Task i of N runs the trials whose index % N == i into DIR/shard_<i>.db (README.md here).
# The array must be 0..N-1 (a throttle such as --array=0-7%4 is fine), or any task ids below
# $TERRANAV_SHARDS to run some shards of that many again. Each task uses
# --cpus-per-task threads (1 when not given). The binary is $TERRANAV, default
# build/release/src/apps/terranav; a relative path is taken in the repository this script
# belongs to ($TERRANAV_REPO, else found from the job's command path), which is also the
# study's --source-dir (scenarios/). Options after DIR go to `terranav study`.
#SBATCH --job-name=terranav-study
#SBATCH --ntasks=1
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "study_array.sbatch: usage: sbatch --array=0-(N-1) study_array.sbatch SPEC.yaml DIR [STUDY_OPTION...]" >&2
  exit 2
fi
spec=$1 dir=$2
shift 2
if [[ -z ${SLURM_ARRAY_TASK_ID:-} || -z ${SLURM_ARRAY_TASK_COUNT:-} ]]; then
  echo "study_array.sbatch: not a job array task (submit with sbatch --array=0-(N-1))" >&2
  exit 2
fi
index=$SLURM_ARRAY_TASK_ID
if [[ -n ${TERRANAV_SHARDS:-} ]]; then
  # Some shards of N again (e.g. --array=3,5 with TERRANAV_SHARDS=8).
  count=$TERRANAV_SHARDS
  if [[ ! $count =~ ^[1-9][0-9]*$ ]] || ((index >= count)); then
    echo "study_array.sbatch: array task $index is not a shard of TERRANAV_SHARDS=$count" >&2
    exit 2
  fi
else
  count=$SLURM_ARRAY_TASK_COUNT
  if [[ ${SLURM_ARRAY_TASK_MIN:-} != 0 || ${SLURM_ARRAY_TASK_MAX:-} != "$((count - 1))" ]]; then
    echo "study_array.sbatch: the array must be 0-$((count - 1)) (one task per shard), got" \
         "${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with $count tasks;" \
         "set TERRANAV_SHARDS=N to run some shards of N" >&2
    exit 2
  fi
fi

# sbatch runs a copy of this script from slurmd's spool folder: the repository is found from the
# path the job was submitted with.
repo=${TERRANAV_REPO:-}
if [[ -z $repo ]]; then
  command_path=$(scontrol show job "$SLURM_JOB_ID" 2>/dev/null | sed -n 's/^ *Command=\([^ ]*\).*/\1/p' | head -n 1)
  [[ -n $command_path && $command_path != /* ]] && command_path=$SLURM_SUBMIT_DIR/$command_path
  if [[ -n $command_path && -f $command_path ]]; then
    repo=$(cd "$(dirname "$command_path")/../.." && pwd)
  else
    repo=$SLURM_SUBMIT_DIR
  fi
fi
terranav=${TERRANAV:-build/release/src/apps/terranav}
[[ $terranav == /* ]] || terranav=$repo/$terranav
if [[ ! -x $terranav ]]; then
  echo "study_array.sbatch: no terranav binary at $terranav (set TERRANAV)" >&2
  exit 2
fi

mkdir -p "$dir"
echo "study_array.sbatch: shard $index/$count of $spec on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} threads"
exec "$terranav" study "$spec" --shard "$index/$count" --db "$dir/shard_$index.db" \
  --output "$dir/shard_$index" --threads "${SLURM_CPUS_PER_TASK:-1}" --source-dir "$repo" "$@"
