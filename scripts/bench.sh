#!/usr/bin/env bash
# Runs the benchmarks and writes them as Markdown to out/bench/bench.md (and to stdout), and
# every figure README.md and docs/*.md quote into those files and docs/figures.json
# (bench/figures.py: the docs' figures all come from this one run; `--keep-docs` leaves them):
# spectrast against Mesa's llvmpipe as a user would compare them, each in its own process
# (bench/process_vs_process.py), on one thread and on every core; the same in one process
# (bench/vs_llvmpipe, what separates the two is in docs/performance.md); the scaling sweeps;
# where a frame's instructions go (callgrind); and the microcontroller budget on the Cortex-M7
# image under qemu-system-arm -icount; the firmware component's sequence on the Cortex-M7 and
# Cortex-M3 images (and the M7 at every strip height of docs/firmware.md's table), the budget
# frame and the boards' frame on both. The machine's load moves timings, so compare the ratios
# of one run, not the milliseconds of two; instruction counts do not move.
#   scripts/bench.sh [--full] [--rounds N] [--keep-docs]
#     --full    every mesh (2k, 100k, 1M sphere, torus) at 320x240, 1280x720, 1920x1080; the
#               default is the goal frame (100k sphere at 1280x720) in every variant
# Both sets add a modelled mesh: Debian's 2CylinderEngine glTF sample (assimp-testmodels,
# 121,496 triangles with vertex normals), read as glTF (scenes/bench/engine-121k.json).
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=goal
rounds=9
keep_docs=0
while [ $# -gt 0 ]; do
  case "$1" in
    --full) set_name=full ;;
    --rounds) rounds="$2"; shift ;;
    --keep-docs) keep_docs=1 ;;
    *) echo "usage: scripts/bench.sh [--full] [--rounds N] [--keep-docs]" >&2; exit 2 ;;
  esac
  shift
done
scripts/bootstrap.sh --all
jobs="$(nproc)"
for preset in default cortex-m7 cortex-m3; do
  cmake --preset "${preset}" >/dev/null
  cmake --build --preset "${preset}" -j "${jobs}" >/dev/null
done
# An M7 runtime image built in build-bench/m7-NAME with one cache variable set.
m7_variant() {
  cmake --preset cortex-m7 -B "build-bench/m7-$1" "-D$2" >/dev/null
  cmake --build "build-bench/m7-$1" --target runtime_mps2 -j "${jobs}" >/dev/null
}
# The strip heights of docs/firmware.md's table besides the sequence's 64 rows, and its carry
# slot counts besides the default (RuntimeConfig).
strip_heights="32 48 80 96"
for rows in ${strip_heights}; do m7_variant "strips-${rows}" "SPECTRAST_RUNTIME_STRIP_ROWS=${rows}"; done
carry_slots="0 32 64"
for slots in ${carry_slots}; do
  m7_variant "carry-${slots}" "SPECTRAST_RUNTIME_CARRY_MESHLETS=${slots}"
done
# Both cores' images without lobe-free meshlets (runtime/lobe_bound.h).
m7_variant "lobe-off" "SPECTRAST_RUNTIME_LOBE_FREE=0"
cmake --preset cortex-m3 -B build-bench/m3-lobe-off -DSPECTRAST_RUNTIME_LOBE_FREE=0 >/dev/null
cmake --build build-bench/m3-lobe-off --target runtime_mps2 -j "${jobs}" >/dev/null

mkdir -p out/bench
raw="$(mktemp -d out/bench/.raw.XXXXXX)"
tmp="$(mktemp out/bench/.bench.md.XXXXXX)"
trap 'rm -rf "${tmp}" "${raw}"' EXIT
qemu="$(command -v qemu-system-arm)"
# An image's output under QEMU with its sizes after it (bench/figures.py reads both).
mps2() {
  local board="$1" elf="$2"
  timeout --kill-after=10 900 "${qemu}" -M "${board}" -nographic -monitor none -serial null \
    -semihosting-config enable=on,target=native -icount shift=0 -kernel "${elf}"
  arm-none-eabi-size "${elf}"
}
mps2 mps2-an500 build-cortex-m7/boards/mps2/runtime_mps2.elf >"${raw}/m7-runtime.txt"
cp "${raw}/m7-runtime.txt" "${raw}/m7-strips-64.txt"
mps2 mps2-an500 build-cortex-m7/boards/mps2/runtime_mps2_fixed.elf >"${raw}/m7-runtime-fixed.txt"
mps2 mps2-an385 build-cortex-m3/boards/mps2/runtime_mps2.elf >"${raw}/m3-runtime.txt"
for rows in ${strip_heights}; do
  mps2 mps2-an500 "build-bench/m7-strips-${rows}/boards/mps2/runtime_mps2.elf" \
    >"${raw}/m7-strips-${rows}.txt"
done
for slots in ${carry_slots}; do
  mps2 mps2-an500 "build-bench/m7-carry-${slots}/boards/mps2/runtime_mps2.elf" \
    >"${raw}/m7-carry-${slots}.txt"
done
mps2 mps2-an500 build-bench/m7-lobe-off/boards/mps2/runtime_mps2.elf >"${raw}/m7-lobe-off.txt"
mps2 mps2-an385 build-bench/m3-lobe-off/boards/mps2/runtime_mps2.elf >"${raw}/m3-lobe-off.txt"
mps2 mps2-an500 build-cortex-m7/boards/mps2/firmware_mps2_budget.elf >"${raw}/m7-budget.txt"
mps2 mps2-an385 build-cortex-m3/boards/mps2/firmware_mps2_budget.elf >"${raw}/m3-budget.txt"
arm-none-eabi-nm -S -C build-cortex-m7/boards/mps2/firmware_mps2_budget.elf \
  >"${raw}/m7-budget-symbols.txt"
mps2 mps2-an500 build-cortex-m7/boards/mps2/firmware_mps2.elf >"${raw}/m7-boards.txt"
mps2 mps2-an385 build-cortex-m3/boards/mps2/firmware_mps2.elf >"${raw}/m3-boards.txt"
# The demo's main job and its simulator run (scripts/demo.sh), the accuracy report and the
# stability cases, whose figures the README quotes too.
scene=scenes/tcs-metals-d65.json
./build/apps/spectrast render "${scene}" -o "${raw}/demo.exr" --error-vs-reference >"${raw}/demo.txt"
./build/apps/spectrast-sim --board boards/host-sim.json "${scene}" --frames 10 --headless \
  --fb "${raw}/host-sim.fb" >"${raw}/sim.txt"
./build/apps/spectrast report --out "${raw}/report" >/dev/null
./build/apps/spectrast stability >"${raw}/stability.txt"
command_line="scripts/bench.sh$(if [ "${set_name}" = full ]; then echo ' --full'; fi) --rounds ${rounds}"
python3 -c 'import json, sys; print(json.dumps(dict(zip(["date", "machine", "commit", "command"], sys.argv[1:]))))' \
  "$(date -u '+%Y-%m-%d %H:%M UTC')" "$(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p')" \
  "$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- . ':!docs' ':!README.md' || echo ' (modified)')" \
  "${command_line}" >"${raw}/run.json"
{
  echo "# spectrast benchmarks"
  echo
  echo "$(date -u '+%Y-%m-%d %H:%M UTC'); $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p');"
  echo "command: \`${command_line}\`"
  echo
  for threads in one all; do
    echo "## Against llvmpipe, each in its own process, $([ ${threads} = one ] && echo 'one thread' || echo 'every core')"
    echo
    bench/process_vs_process.py build --set "${set_name}" --scene scenes/bench/engine-121k.json \
      --threads "${threads}" --rounds "$(( (rounds + 1) / 2 ))" | tee "${raw}/pvp-${threads}.md"
    echo
  done
  echo "## Against llvmpipe in one process, one thread (frames alternating; docs/performance.md)"
  echo
  ./build/bench/vs_llvmpipe --threads one --set "${set_name}" --rounds "${rounds}" --target srgb8
  echo
  echo "## How frame time grows"
  echo
  ./build/bench/scaling --rounds "${rounds}" | tee "${raw}/scaling.md"
  echo
  echo "## Where a frame's instructions go (100k sphere, 1280x720, baked float, one thread)"
  echo
  bench/stage_profile.py build scenes/bench/sphere-100k.json | tee "${raw}/stage.md"
  echo
  echo "## The firmware component's sequence (scenes/mcu-sequence.json, 36 frames, 320x240)"
  echo
  for image in m7-runtime m7-runtime-fixed m3-runtime; do
    echo "${image}: $(grep 'per frame (strips)' "${raw}/${image}.txt")"
    grep '^RAM' "${raw}/${image}.txt"
  done
  echo
  echo "## Microcontroller budget: 20k triangles, 320x240, per-pixel Blinn, baked, fixed-mcu"
  echo
  # From the image's run and its symbols saved above, not read from the ELF again.
  instructions=$(sed -n 's/.*instructions per frame: \([0-9]*\).*/\1/p' "${raw}/m7-budget.txt")
  read -r text data bss _ < <(tail -1 "${raw}/m7-budget.txt")
  symbol_bytes() {
    local hex
    hex=$(awk -v s="$1" '$0 ~ s && !found {print $2; found = 1}' "${raw}/m7-budget-symbols.txt")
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
  grep '^frame' "${raw}/m7-budget.txt" | sed 's/^/frame on the board: /'
  echo
  echo "Where its instructions go (bench/mps2_profile.py: every executed block, per function):"
  echo
  bench/mps2_profile.py build-cortex-m7/boards/mps2/firmware_mps2_budget.elf --top 10 |
    sed -n '/^| instructions/,$p'
} | tee "${tmp}"
mv "${tmp}" out/bench/bench.md
bench/figures.py collect "${raw}" out/bench/figures.json
rm -rf out/bench/raw
mv "${raw}" out/bench/raw  # what each measurement printed, for whoever measures again
trap - EXIT
echo "bench: wrote out/bench/bench.md, out/bench/figures.json and out/bench/raw/"
if [ "${keep_docs}" = 0 ]; then
  bench/figures.py write out/bench/figures.json
  echo "bench: README.md, docs/*.md and docs/figures.json now quote this run"
fi
