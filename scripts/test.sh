#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs every test, then builds and runs the whole
# suite again under AddressSanitizer + UBSan (preset sanitize). Idempotent.
# --release-only skips the sanitizer pass (about 20 minutes more on 2 cores).
# The sanitizer pass reruns a failed test once (ctest --repeat until-pass:2): instrumented code
# is several times slower, and a planner stopped by its clock at another moment may take
# another branch; a memory error or a leak of terranav's own is found again on the rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
if [[ ${1:-} != --release-only ]]; then
  start=$(date +%s)
  cmake --preset sanitize >/dev/null
  cmake --build --preset sanitize -j "$jobs"
  ctest --preset sanitize -j "$jobs" --repeat until-pass:2
  echo "sanitize build and tests: $(($(date +%s) - start)) s"
fi
