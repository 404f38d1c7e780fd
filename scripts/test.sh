#!/usr/bin/env bash
# Sets up, builds and runs every test: the default (Release) preset, then the whole suite again
# under the asan preset (AddressSanitizer + UndefinedBehaviorSanitizer, no recovery).
# Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
jobs="$(nproc)"

for preset in default asan; do
  echo "== preset ${preset}: configure and build"
  cmake --preset "${preset}" >/dev/null
  cmake --build --preset "${preset}" -j "${jobs}"
  echo "== preset ${preset}: ctest"
  if [ "${preset}" = asan ]; then
    # The cross-architecture check compiles and runs non-sanitized cross binaries: once is enough.
    ctest --preset "${preset}" -j "${jobs}" -LE cross
  else
    ctest --preset "${preset}" -j "${jobs}"
  fi
done
echo "== fuzzing: every target, a fixed number of runs from a fixed seed (scripts/fuzz.sh)"
scripts/fuzz.sh --runs 4000
echo "test: every preset passed, and the fuzz targets found nothing"
