#!/usr/bin/env bash
# Builds the example firmware with nothing but a compiler: the firmware component's sources from
# a spectrast checkout (no build of the project), this folder, and a prepared pack as C++
# (`pack_assets SCENE.json PACK.spak --cpp PACK.cpp kExamplePack`, run once on a desktop).
#   build.sh SPECTRAST_SOURCE PACK.cpp OUT_DIR m7|m3|host
# Writes OUT_DIR/example-TARGET(.elf). The flags every target needs for the same frames:
# -ffp-contract=off (no fused multiply-adds, so float results are IEEE single ops everywhere) and
# the tile size the component is built for (-DSPECTRAST_TILE_SIZE=32: strips of 32 rows).
set -euo pipefail
src="$1"
pack_cpp="$2"
out="$3"
target="$4"
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$out"
# The firmware component: runtime/ and the rasterizer it draws with (headers from spectral/),
# listed in runtime/component_sources.txt.
mapfile -t sources < "$src/runtime/component_sources.txt"
common=(-std=c++20 -O2 -ffp-contract=off -fno-exceptions -fno-rtti -DSPECTRAST_TILE_SIZE=32
        -I "$src" -I "$here")
files=("${sources[@]/#/$src/}" "$here/app.cpp" "$pack_cpp")
case "$target" in
  m7 | m3)
    if [ "$target" = m7 ]; then
      cpu=(-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard)
    else
      cpu=(-mcpu=cortex-m3 -mthumb -mfloat-abi=soft)
    fi
    arm-none-eabi-g++ "${common[@]}" "${cpu[@]}" -ffunction-sections -fdata-sections \
      -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -T "$here/mps2.ld" \
      "${files[@]}" "$here/mps2_main.cpp" -o "$out/example-$target.elf"
    arm-none-eabi-size "$out/example-$target.elf"
    ;;
  host)
    g++ "${common[@]}" "${files[@]}" "$here/host_main.cpp" -o "$out/example-host"
    ;;
  *)
    echo "build.sh: the target is m7, m3 or host, not $target" >&2
    exit 2
    ;;
esac
