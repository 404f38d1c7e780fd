#!/usr/bin/env bash
# The embedding guide's example (examples/embed/) built as a firmware team would build it, with
# nothing but the compilers and the prepared pack: on the host, for the Cortex-M7 (MPS2 AN500) and
# for the Cortex-M3 (AN385), each run; the three print the same frame checksums.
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
for target in m7 m3; do
  "$src/examples/embed/build.sh" "$src" "$work/example_pack.cpp" "$work" "$target"
done
run_board mps2-an500 "$work/example-m7.elf" > "$work/m7.txt"
run_board mps2-an385 "$work/example-m3.elf" > "$work/m3.txt"
cat "$work/host.txt"
[ "$(grep -c '^frame [0-7] crc32 [0-9a-f]* ok$' "$work/host.txt")" = 8 ] || { echo "the host run did not draw 8 frames" >&2; exit 1; }
# The frames, not the memory line: a 64-bit host's pointers make its renderer state larger.
frames() { grep '^frame ' "$1"; }
for target in m7 m3; do
  cat "$work/$target.txt"
  [ "$(frames "$work/host.txt")" = "$(frames "$work/$target.txt")" ] ||
    { echo "the $target frames differ from the host's" >&2; exit 1; }
done
echo "embed example: host, Cortex-M7 and Cortex-M3 frames equal"
