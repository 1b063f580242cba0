#!/usr/bin/env bash
# Closed-loop trial on fresh terrain: MAPS seeded 8 x 8 m scenarios (Gaussian hills and a 0.5 m
# wall across the way, open at one end, 4.5 to 6.0 m up), each with a start 1.5 m from the west
# edge facing a goal 5.5 m east of it behind the wall. Maps with no path on the ground truth (or
# a hill under the start or the goal) are skipped. `terranav navigate --start --goal` runs on
# each map for every preset and plant given; prints one line per run and the goals reached per
# preset and plant.
# Usage: scripts/navigate_trial.sh [MAPS] [PRESET...]   (default: 12 maps, terranav_sr terranav_st)
# Env: FIRST (the first map's seed, default 1), PLANTS (default "kinematic bullet"), TERRANAV
# (the binary), OUT (scenario and figure folder, default a fresh temporary one).
set -euo pipefail
cd "$(dirname "$0")/.."
maps=${1:-12}
first=${FIRST:-1}
shift || true
presets=("$@")
[[ ${#presets[@]} -gt 0 ]] || presets=(terranav_sr terranav_st)
plants=${PLANTS:-kinematic bullet}
terranav=${TERRANAV:-build/release/src/apps/terranav}
out=${OUT:-$(mktemp -d)}
mkdir -p "$out"

declare -A reached runs
for ((seed = first; seed < first + maps; ++seed)); do
  wall_end=$(awk -v s="$seed" 'BEGIN { printf "%.2f", 4.5 + 1.5 * ((s * 7) % 11) / 10 }')
  scenario="$out/wall_hills_$seed.yaml"
  cat >"$scenario" <<EOF
name: wall_hills_$seed
seed: $seed
terrain:
  size: [8.0, 8.0]
  origin: [0.0, 0.0]
  resolution: 0.05
  primitives:
    - {type: bumps, count: 6, amplitude: [0.1, 0.35], radius: [0.3, 0.8]}
    - {type: box, min: [3.9, 0.0], max: [4.1, $wall_end], top: 0.5}
EOF
  plan=$("$terranav" plan "$scenario" --start 1.5,2 --goal 7,2 -o "$out/plan_$seed.png" 2>&1 || true)
  if ! grep -q "status solved" <<<"$plan"; then
    echo "wall_hills_$seed: skipped (no path on the ground truth, or a hill under the start or goal)"
    continue
  fi
  for preset in "${presets[@]}"; do
    for plant in $plants; do
      line=$("$terranav" navigate "$scenario" --start 1.5,2 --goal 7,2 --controller "$preset" \
        --plant "$plant" -o "$out/navigate_${seed}_$(basename "$preset" .yaml)_$plant.png" 2>&1 |
        grep "start-goal: " | tail -1 || true)
      outcome=$(sed -n 's/.*start-goal: \([a-z]*\),.*/\1/p' <<<"$line")
      echo "wall_hills_$seed $preset $plant: ${outcome:-error: $line}"
      key="$preset $plant"
      runs[$key]=$((${runs[$key]:-0} + 1))
      [[ $outcome == reached ]] && reached[$key]=$((${reached[$key]:-0} + 1))
    done
  done
done
echo "goals reached (scenarios and figures in $out):"
for preset in "${presets[@]}"; do
  for plant in $plants; do
    key="$preset $plant"
    echo "  $key: ${reached[$key]:-0} of ${runs[$key]:-0}"
  done
done
