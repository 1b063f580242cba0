#!/usr/bin/env bash
# The main job: installs what is missing, builds (Release), then
#  1. analyses and renders the default scenarios (results/terrain/),
#  2. runs the paper's Table 1 experiment (results/table1/): the procedural maps always, the
#     authors' maps when their folder is there (--authors-data DIR, $TERRANAV_AUTHORS_DATA, or
#     ../shared/reference/authors-experiments).
# Idempotent: finished Table 1 tasks are cached in results/table1/.runs and not run again.
# Extra arguments go to `terranav bench table1` (e.g. --tasks 10 for a quick look).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
terranav=build/release/src/apps/terranav

authors_dir=${TERRANAV_AUTHORS_DATA:-}
if [ -z "$authors_dir" ] && [ -d ../shared/reference/authors-experiments ]; then
  authors_dir=../shared/reference/authors-experiments
fi

out=results/terrain
mkdir -p "$out"
scenarios=(cone ramp pits sim_world)
if [ -n "$authors_dir" ] && [ -d "$authors_dir" ]; then
  scenarios=(authors_map_1 "${scenarios[@]}")
else
  echo "run: no authors' data folder found; running the procedural scenarios only" >&2
fi
for name in "${scenarios[@]}"; do
  "$terranav" analyze "scenarios/$name.yaml" --summary "$out/$name.md" >/dev/null
  "$terranav" render "scenarios/$name.yaml" -o "$out/$name.png" --tasks --untraversable
done

"$terranav" bench table1 --replay-bullet --output results/table1 "$@"
echo "run: terrain summaries and figures in $out/, Table 1 in results/table1/table1.md"
