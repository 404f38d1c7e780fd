#!/usr/bin/env bash
# Sets up, builds and runs every test: the host (Release) build; the aarch64 and armhf cross
# builds, whose unit tests run under qemu-user; the Cortex-M3 and Cortex-M7 images under
# qemu-system-arm; the host suite, with the virtual board (Debian's arm64 kernel under
# qemu-system-aarch64); the host suite again under AddressSanitizer + UndefinedBehaviorSanitizer;
# and the fuzz targets. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh --all
jobs="$(nproc)"
# Each stage's wall time, printed as it ends (where a CI run's minutes go).
stage_start=$SECONDS
stage_done() {
  echo "-- $1: $((SECONDS - stage_start)) s"
  stage_start=$SECONDS
}

build() {
  echo "== preset $1: configure and build"
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "${jobs}"
  stage_done "build $1"
}

# The host build first: the cross builds compile its generated sources and compare against it.
build default
for preset in aarch64 armhf cortex-m3 cortex-m7; do
  build "${preset}"
  echo "== preset ${preset}: ctest"
  ctest --preset "${preset}" -j "${jobs}"
  stage_done "ctest ${preset}"
done
echo "== preset default: ctest"
ctest --preset default -j "${jobs}"
stage_done "ctest default"
# The asan build (CMakePresets.json) is -O1 (AddressSanitizer's own advice: a third less compile
# time than -O2 on the largest sources, and the sanitizers see the same code paths) with line
# tables only (-g1: what the sanitizers' reports print, a quarter less compile time than -g), and
# leaves out the benchmarks, whose tests the asan test preset does not run.
build asan
echo "== preset asan: ctest"
# The asan test preset leaves out the labels board (the virtual board runs the aarch64 build's
# firmware, not sanitized code), bench (the llvmpipe comparison runs Mesa, not ours and not
# leak-free: once is enough), install (consumers built against the installed libraries, whose
# packaging does not depend on sanitizers) and soak (not in the default run). A preset's label
# filter is not replaced by -LE on the command line, so it is stated there only.
ctest --preset asan -j "${jobs}"
stage_done "ctest asan"
echo "== fuzzing: every target, a fixed number of runs from a fixed seed (scripts/fuzz.sh)"
scripts/fuzz.sh --runs 4000
stage_done "fuzzing"
echo "test: every preset passed, and the fuzz targets found nothing"
