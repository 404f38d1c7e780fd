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
  ctest --preset "${preset}" -j "${jobs}"
done
echo "test: every preset passed"
