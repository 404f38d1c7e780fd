#!/usr/bin/env bash
# Runs the benchmarks and writes them as Markdown to out/bench/bench.md (and to stdout):
# spectrast against Mesa's llvmpipe as a user would compare them, each in its own process
# (bench/process_vs_process.py), on one thread and on every core; the same in one process
# (bench/vs_llvmpipe, what separates the two is in docs/performance.md); the scaling sweeps;
# where a frame's instructions go (callgrind); and the microcontroller budget on the Cortex-M7
# image under qemu-system-arm -icount. The machine's load moves timings, so compare the ratios
# of one run, not the milliseconds of two.
#   scripts/bench.sh [--full] [--rounds N]
#     --full    every mesh (2k, 100k, 1M sphere, torus) at 320x240, 1280x720, 1920x1080; the
#               default is the goal frame (100k sphere at 1280x720) in every variant
# Both sets add a modelled mesh: Debian's 2CylinderEngine glTF sample (assimp-testmodels,
# 121,496 triangles with vertex normals), read as glTF (scenes/bench/engine-121k.json).
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=goal
rounds=9
while [ $# -gt 0 ]; do
  case "$1" in
    --full) set_name=full ;;
    --rounds) rounds="$2"; shift ;;
    *) echo "usage: scripts/bench.sh [--full] [--rounds N]" >&2; exit 2 ;;
  esac
  shift
done
scripts/bootstrap.sh --all
jobs="$(nproc)"
cmake --preset default >/dev/null
cmake --build --preset default -j "${jobs}" >/dev/null
cmake --preset cortex-m7 >/dev/null
cmake --build --preset cortex-m7 -j "${jobs}" >/dev/null


mkdir -p out/bench
tmp="$(mktemp out/bench/.bench.md.XXXXXX)"
trap 'rm -f "${tmp}"' EXIT
{
  echo "# spectrast benchmarks"
  echo
  echo "$(date -u '+%Y-%m-%d %H:%M UTC'); $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p');"
  echo "command: \`scripts/bench.sh$([ "${set_name}" = full ] && echo ' --full') --rounds ${rounds}\`"
  echo
  for threads in one all; do
    echo "## Against llvmpipe, each in its own process, $([ ${threads} = one ] && echo 'one thread' || echo 'every core')"
    echo
    bench/process_vs_process.py build --set "${set_name}" --scene scenes/bench/engine-121k.json \
      --threads "${threads}" --rounds "$(( (rounds + 1) / 2 ))"
    echo
  done
  echo "## Against llvmpipe in one process, one thread (frames alternating; docs/performance.md)"
  echo
  ./build/bench/vs_llvmpipe --threads one --set "${set_name}" --rounds "${rounds}" --target srgb8
  echo
  echo "## How frame time grows"
  echo
  ./build/bench/scaling --rounds "${rounds}"
  echo
  echo "## Where a frame's instructions go (100k sphere, 1280x720, baked float, one thread)"
  echo
  bench/stage_profile.py build scenes/bench/sphere-100k.json
  echo
  echo "## Microcontroller budget: 20k triangles, 320x240, per-pixel Blinn, baked, fixed-mcu"
  echo
  elf=build-cortex-m7/boards/mps2/firmware_mps2_budget.elf
  run=$(boards/mps2/run_mps2.sh "$(command -v qemu-system-arm)" mps2-an500 "${elf}" \
    build/boards/firmware_host_budget)
  instructions=$(echo "${run}" | sed -n 's/.*instructions per frame: \([0-9]*\).*/\1/p')
  read -r text data bss _ < <(arm-none-eabi-size "${elf}" | tail -1)
  symbol_bytes() {
    local hex
    # awk reads nm's whole output (no early exit): under pipefail nm must not die of SIGPIPE.
    hex=$(arm-none-eabi-nm -S -C "${elf}" | awk -v s="$1" '$0 ~ s && !found {print $2; found = 1}')
    echo $((16#${hex}))
  }
  echo "| Cortex-M7 (mps2-an500, -icount shift=0) | value |"
  echo "|---|---|"
  echo "| instructions per frame | ${instructions} (goal: 20,000,000) |"
  echo "| flash (text + data) | $((text + data)) bytes |"
  echo "| RAM (data + bss) | $((data + bss)) bytes |"
  echo "| tile buffers (colour + depth, sized for 4x MSAA) | $(symbol_bytes "g_workspace$") bytes |"
  echo "| rasterizer arena (setups, bins) | $(symbol_bytes "g_arena$") bytes |"
  echo "| framebuffer (RGB565) | $(symbol_bytes "g_framebuffer$") bytes |"
  echo
  echo "${run}" | grep '^  frame' | sed 's/^  /frame on the board: /'
  echo
  echo "Where its instructions go (bench/mps2_profile.py: every executed block, per function):"
  echo
  bench/mps2_profile.py "${elf}" --top 10 | sed -n '/^| instructions/,$p'
} | tee "${tmp}"
mv "${tmp}" out/bench/bench.md
trap - EXIT
echo "bench: wrote out/bench/bench.md"
