#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (-fsanitize=fuzzer,address,undefined) and runs each for
# SECONDS (default 60), starting from its seed corpus in tests/fuzz/corpus/. New interesting
# inputs go to build-fuzz/corpus/TARGET; a crash is saved to build-fuzz/crash-TARGET-* and fails
# the run: copy it into tests/fuzz/corpus/TARGET/ so it becomes a regression test.
# Usage: scripts/fuzz.sh [SECONDS]       run each target for SECONDS (default 60)
#        scripts/fuzz.sh --runs N        N executions each with a fixed seed: deterministic (CI)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--runs" ]; then
  limit=(-runs="${2:?--runs needs a count}" -seed=1)
  seconds=600
  what="${2} runs"
else
  seconds="${1:-60}"
  limit=(-max_total_time="$seconds")
  what="${seconds}s"
fi
scripts/bootstrap.sh --all >/dev/null
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DSPECTRAST_FUZZ=ON -DSPECTRAST_WERROR=OFF -DSPECTRAST_BUILD_BENCH=OFF >/dev/null
targets=(scene obj gltf spectrum raster asset_pack image)
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  echo "== fuzz_$t for $what"
  log="build-fuzz/fuzz_$t.log"
  if ! timeout $((seconds + 60)) "build-fuzz/tests/fuzz/fuzz_$t" "${limit[@]}" -timeout=10 \
      -rss_limit_mb=4096 -artifact_prefix="build-fuzz/crash-$t-" "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" \
      >"$log" 2>&1; then
    echo "fuzz_$t found a problem:"
    tail -40 "$log"
    status=1
  fi
  # libFuzzer's last status line: executions, coverage (cov: edges), corpus size.
  grep -E "^#[0-9]+.*(DONE|pulse|NEW|REDUCE)" "$log" | tail -1 | sed "s/^/  fuzz_$t: /"
done
exit $status
