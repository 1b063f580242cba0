#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan) and runs each for SECONDS
# (default 600), JOBS targets at a time (default: the number of cores). Seeds come from
# tests/fuzz/seeds, tests/data, scenarios/ and tests/bad_inputs/cases; each target's corpus grows
# in build/fuzz/corpus/<target> across runs, and a crashing input lands in
# build/fuzz/artifacts/<target>/. Prints executions and coverage per target and writes them to
# build/fuzz/summary.txt. Exit status 1 if any target found a crash, a leak or a timeout.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: authors_xml ascii_grid png_heightmap
#        movingai point_cloud tum_trajectory yaml_options)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(authors_xml ascii_grid png_heightmap movingai point_cloud
                                        tum_trajectory yaml_options)
jobs=${JOBS:-$(nproc)}

./scripts/install-deps.sh
if ! command -v clang++ >/dev/null || ! dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null |
    grep -q "install ok installed"; then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    clang libclang-rt-14-dev
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

out=build/fuzz
cases=tests/bad_inputs/cases
# Seeds: plain files are copied; point_cloud and yaml_options inputs start with one byte that
# picks the extension or the schema (see the targets' sources).
prefixed() {  # prefixed BYTE FILE DEST
  [[ -f $2 ]] || return 0
  { printf "\\x$(printf %02x "$1")"; cat "$2"; } >"$3"
}
copy_files() {  # copy_files DEST FILE... (folders among the bad inputs are skipped)
  local dest=$1 f
  shift
  for f in "$@"; do [[ -f $f ]] && cp "$f" "$dest"/; done
  return 0
}
prepare_seeds() {
  local t=$1 dir=$out/seeds/$1
  rm -rf "$dir" && mkdir -p "$dir"
  case $t in
    authors_xml) copy_files "$dir" tests/fuzz/seeds/authors_xml/* "$cases"/*.xml ;;
    ascii_grid) copy_files "$dir" tests/fuzz/seeds/ascii_grid/* "$cases"/*.asc ;;
    movingai) copy_files "$dir" tests/fuzz/seeds/movingai/* tests/data/movingai/* ;;
    tum_trajectory) copy_files "$dir" tests/fuzz/seeds/tum_trajectory/* "$cases"/tum_*.txt ;;
    png_heightmap)
      for png in "$cases"/*.png; do
        local side=${png%.png}.yaml
        [[ -f $side && -f $png ]] || continue
        { cat "$side"; printf '\0'; cat "$png"; } >"$dir/$(basename "${png%.png}")"
      done ;;
    point_cloud)
      for f in tests/fuzz/seeds/point_cloud/* "$cases"/*.pcd "$cases"/*.xyz "$cases"/*.ply; do
        case $f in *.pcd) prefixed 0 "$f" "$dir/$(basename "$f")" ;;
                   *.xyz) prefixed 1 "$f" "$dir/$(basename "$f")" ;;
                   *.ply) prefixed 2 "$f" "$dir/$(basename "$f")" ;; esac
      done ;;
    yaml_options)
      for f in scenarios/*.yaml "$cases"/scen_*.yaml "$cases"/uses_*.yaml; do
        prefixed 0 "$f" "$dir/scenario_$(basename "$f")"
      done
      for f in scenarios/controllers/*.yaml "$cases"/controllers/*.yaml; do
        prefixed 1 "$f" "$dir/controller_$(basename "$f")"
      done
      for f in scenarios/robots/*.yaml "$cases"/robots/*.yaml; do
        prefixed 2 "$f" "$dir/robot_$(basename "$f")"
      done
      for f in "$cases"/mapper_*.yaml; do prefixed 3 "$f" "$dir/mapper_$(basename "$f")"; done ;;
    *) echo "fuzz.sh: unknown target '$t'" >&2; exit 2 ;;
  esac
}

run_target() {
  local t=$1
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t"
  echo "fuzz.sh: $t for $seconds s"
  "$out/tests/fuzz/fuzz_$t" "$out/corpus/$t" "$out/seeds/$t" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/$t/" >"$out/$t.log" 2>&1
}
export -f run_target
export out seconds

for t in "${targets[@]}"; do prepare_seeds "$t"; done
status=0
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_target {}' || status=1

{
  printf '%-14s %12s %10s %8s %8s  %s\n' target executions exec/s cov ft result
  for t in "${targets[@]}"; do
    log=$out/$t.log
    execs=$(grep -oP 'stat::number_of_executed_units:\s*\K[0-9]+' "$log" | tail -1)
    rate=$(grep -oP 'stat::average_exec_per_sec:\s*\K[0-9]+' "$log" | tail -1)
    cov=$(grep -oP '\bcov: \K[0-9]+' "$log" | tail -1)
    ft=$(grep -oP '\bft: \K[0-9]+' "$log" | tail -1)
    result=clean
    if grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|deadly signal' "$log"; then
      result="FOUND: $(ls "$out/artifacts/$t" | head -1)"
      status=1
    fi
    printf '%-14s %12s %10s %8s %8s  %s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$result"
  done
} | tee "$out/summary.txt"
exit $status
