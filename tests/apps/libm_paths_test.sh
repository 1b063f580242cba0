#!/usr/bin/env bash
# glibc's libm picks its code for sin, cos, exp, log, atan and more by CPU (FMA and AVX2
# variants on most machines, SSE2 on older ones). A small study run both ways, the second with
# those variants switched off (GLIBC_TUNABLES), must give the same trials to the last digit:
# no result depends on which machine's libm path ran. Both plants: Bullet calls libm too.
set -euo pipefail
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/paths.yaml" <<'SPEC'
name: paths
seeds: 1
tasks: 2
scenarios:
  - scenarios/pits.yaml
  - {generate: cone, variants: 1, tasks: 2, seed: 3}
methods: {SR+: terranav_sr, ST+: terranav_st}
factors: {reference: [line, global], plant: [kinematic, bullet]}
SPEC
rows() {
  sqlite3 "$1" "SELECT trial_id, status, steps, printf('%.17g %.17g %.17g', sim_time_s,
                path_length_m, final_distance_m), safe, physically_safe, events FROM trials
                ORDER BY trial_id"
}
"$bin" study "$work/paths.yaml" --output "$work/default" --threads 1 --no-report 2>/dev/null
GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX \
  "$bin" study "$work/paths.yaml" --output "$work/sse2" --threads 1 --no-report 2>/dev/null
rows "$work/default/study.db" >"$work/default.txt"
rows "$work/sse2/study.db" >"$work/sse2.txt"
[ "$(wc -l <"$work/default.txt")" -eq 32 ] || { echo "expected 32 trials"; exit 1; }
if ! cmp -s "$work/default.txt" "$work/sse2.txt"; then
  echo "the trials differ between libm's code paths:"
  diff "$work/default.txt" "$work/sse2.txt" | head -20
  exit 1
fi
grep -qw fma /proc/cpuinfo || echo "note: this CPU has no FMA, so both runs took the SSE2 path"
echo "32 trials identical with libm's default and SSE2 code paths"
