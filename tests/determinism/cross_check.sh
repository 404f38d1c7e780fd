#!/usr/bin/env bash
# Builds tests/determinism/golden.cpp with the aarch64 and armhf cross compilers, runs each under
# qemu-user, and fails unless every digest equals the host build's.
# Usage: cross_check.sh HOST_GOLDEN SOURCE_DIR WORK_DIR
set -euo pipefail
host_binary="$1"
src="$2"
work="$3"
mkdir -p "$work"
want=$("$host_binary")
echo "host (x86-64):"
echo "$want" | sed 's/^/  /'
status=0
for target in "aarch64-linux-gnu qemu-aarch64-static" "arm-linux-gnueabihf qemu-arm-static"; do
  set -- $target
  triple="$1"
  emulator="$2"
  compiler="${triple}-g++"
  for tool in "$compiler" "$emulator"; do
    if ! command -v "$tool" >/dev/null; then
      echo "cross check: $tool is missing; scripts/bootstrap.sh installs it" >&2
      exit 1
    fi
  done
  binary="$work/golden-$triple"
  timeout 300 "$compiler" -std=c++20 -O2 -ffp-contract=off -static -I"$src" \
    -DSPECTRAST_TILE_SIZE=32 "$src/tests/determinism/golden.cpp" "$src/raster/clip.cpp" \
    "$src/raster/rasterizer.cpp" "$src/raster/setup.cpp" -o "$binary"
  got=$(timeout 300 "$emulator" "$binary")
  echo "$triple under $emulator:"
  echo "$got" | sed 's/^/  /'
  if [ "$got" != "$want" ]; then
    echo "cross check: $triple differs from the host" >&2
    status=1
  fi
done
[ $status -eq 0 ] && echo "cross check: every architecture gives the same bits"
exit $status
