#!/usr/bin/env bash
# Builds tests/determinism/golden.cpp and the firmware image (the baked scene, rendered in fixed
# point) with the aarch64 and armhf cross compilers, runs each under qemu-user, and fails unless
# every digest and frame hash equals the host build's.
# Usage: cross_check.sh HOST_GOLDEN HOST_FIRMWARE GENERATED_SCENE_CPP SOURCE_DIR WORK_DIR
set -euo pipefail
host_binary="$1"
host_firmware="$2"
scene_cpp="$3"
src="$4"
work="$5"
mkdir -p "$work"
want=$("$host_binary"; "$host_firmware")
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
  firmware="$work/firmware-$triple"
  raster=("$src/raster/clip.cpp" "$src/raster/rasterizer.cpp" "$src/raster/setup.cpp")
  flags=(-std=c++20 -O2 -ffp-contract=off -static -I"$src" -DSPECTRAST_TILE_SIZE=32)
  timeout 300 "$compiler" "${flags[@]}" "$src/tests/determinism/golden.cpp" "${raster[@]}" -o "$binary"
  timeout 600 "$compiler" "${flags[@]}" -fno-exceptions -fno-rtti "$src/boards/firmware/host_main.cpp" \
    "$src/boards/firmware/render_frame.cpp" "$scene_cpp" "${raster[@]}" -o "$firmware"
  got=$(timeout 300 "$emulator" "$binary"; timeout 300 "$emulator" "$firmware")
  echo "$triple under $emulator:"
  echo "$got" | sed 's/^/  /'
  if [ "$got" != "$want" ]; then
    echo "cross check: $triple differs from the host" >&2
    status=1
  fi
done
[ $status -eq 0 ] && echo "cross check: every architecture gives the same bits"
exit $status
