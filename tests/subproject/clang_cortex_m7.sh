#!/bin/sh
# spectrast as a subproject of a Cortex-M7 project built with clang:
#   clang_cortex_m7.sh SOURCE_DIR WORK_DIR
# configures tests/subproject with cmake/toolchains/clang-cortex-m7.cmake, builds the
# freestanding libraries and the consumer, and checks that what came out is Cortex-M7 code.
set -eu
src=$1
work=$2
rm -rf "$work"
cmake -S "$src/tests/subproject" -B "$work" -DSPECTRAST_SOURCE="$src" \
  -DCMAKE_TOOLCHAIN_FILE="$src/cmake/toolchains/clang-cortex-m7.cmake" >"$work.log" 2>&1 || {
  cat "$work.log"
  exit 1
}
cmake --build "$work" -j2
for lib in raster/libspectrast_raster.a spectral/libspectrast_spectral.a \
    runtime/libspectrast_runtime.a; do
  arm-none-eabi-readelf -A "$work/spectrast/$lib" | grep -q 'Tag_CPU_name: "cortex-m7"' || {
    echo "clang_cortex_m7: $lib is not Cortex-M7 code"
    exit 1
  }
done
arm-none-eabi-readelf -p .comment "$work/spectrast/runtime/libspectrast_runtime.a" | grep -q clang
echo "clang_cortex_m7: raster, spectral and runtime built by clang for the Cortex-M7"
