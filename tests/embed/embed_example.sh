#!/usr/bin/env bash
# The embedding guide's example (examples/embed/) built as a firmware team would build it, with
# nothing but the compilers and the prepared pack: on the host, for the Cortex-M7 (MPS2 AN500) and
# for the Cortex-M3 (AN385), each run; each board prints the frame checksums of the host running
# the board's vertex stage (the M7's float, the M3's fixed point).
#   embed_example.sh SOURCE_DIR PACK_ASSETS WORK
set -euo pipefail
src="$1"
pack_assets="$2"
work="$3"
rm -rf "$work"
mkdir -p "$work"
"$pack_assets" "$src/examples/embed/scene.json" "$work/example.spak" --cpp "$work/example_pack.cpp" kExamplePack
run_board() {  # run_board MACHINE ELF: its semihosted output (QEMU writes it to stderr), bounded in time
  timeout 300 qemu-system-arm -M "$1" -nographic -monitor none -serial null \
    -semihosting-config enable=on,target=native -kernel "$2" 2>&1
}
"$src/examples/embed/build.sh" "$src" "$work/example_pack.cpp" "$work" host
"$work/example-host" > "$work/host.txt"
"$work/example-host" fixed > "$work/host-fixed.txt"
for target in m7 m3; do
  "$src/examples/embed/build.sh" "$src" "$work/example_pack.cpp" "$work" "$target"
done
run_board mps2-an500 "$work/example-m7.elf" > "$work/m7.txt"
run_board mps2-an385 "$work/example-m3.elf" > "$work/m3.txt"
cat "$work/host.txt"
for run in host host-fixed; do
  [ "$(grep -c '^frame [0-7] crc32 [0-9a-f]* ok$' "$work/$run.txt")" = 8 ] ||
    { echo "the $run run did not draw 8 frames" >&2; exit 1; }
done
# The frames, not the memory line: a 64-bit host's pointers make its renderer state larger.
frames() { grep '^frame ' "$1"; }
for pair in "m7 host" "m3 host-fixed"; do
  set -- $pair
  cat "$work/$1.txt"
  [ "$(frames "$work/$2.txt")" = "$(frames "$work/$1.txt")" ] ||
    { echo "the $1 frames differ from the host's ($2)" >&2; exit 1; }
done
echo "embed example: the Cortex-M7's frames equal the host's float stage, the Cortex-M3's its fixed"
