#!/usr/bin/env bash
# Boots the firmware image on QEMU's MPS2 board with semihosting and instruction counting
# (-icount shift=0), and fails unless its frame line equals the host image's. Prints the image's
# text, data and bss sizes and the instructions the frame took.
# Usage: run_mps2.sh QEMU_SYSTEM_ARM BOARD FIRMWARE.elf HOST_FIRMWARE [HOST_ARGUMENTS...]
set -euo pipefail
qemu="$1"
board="$2"
elf="$3"
host="$4"
shift 4
if [ ! -x "$host" ]; then
  echo "run_mps2: $host is missing: build the host first (cmake --build build)" >&2
  exit 1
fi
want=$(timeout 300 "$host" "$@" | grep '^frame ')
out=$(timeout --kill-after=10 600 "$qemu" -M "$board" -nographic -monitor none -serial null \
  -semihosting-config enable=on,target=native -icount shift=0 -kernel "$elf") || {
  echo "run_mps2: $board exited with status $? after printing:" >&2
  echo "$out" >&2
  exit 1
}
echo "$board:"
echo "$out" | sed 's/^/  /'
arm-none-eabi-size "$elf" | sed 's/^/  /'
got=$(echo "$out" | grep '^frame ' || true)
echo "host: $want"
if [ "$got" != "$want" ]; then
  echo "run_mps2: the $board frame differs from the host's" >&2
  exit 1
fi
