#!/usr/bin/env bash
# Boots an image that faults on purpose and checks that the fault is reported: a failing exit
# (not a hang or a QEMU lockup), the fault's name, the stacked pc, the fault status registers and,
# for a bus fault, the faulting address.
# Usage: run_fault.sh QEMU_SYSTEM_ARM BOARD FAULT.elf bus|undefined
set -euo pipefail
qemu="$1"
board="$2"
elf="$3"
kind="$4"
status=0
out=$(timeout --kill-after=10 60 "$qemu" -M "$board" -nographic -monitor none -serial null \
  -semihosting-config enable=on,target=native -kernel "$elf" 2>&1) || status=$?
echo "$out"
fail() { echo "run_fault: $*" >&2; exit 1; }
[ "$status" -ne 0 ] || fail "the image exited 0 after its fault"
[ "$status" -ne 124 ] && [ "$status" -ne 137 ] || fail "the image hung (timeout)"
! grep -q "Lockup" <<<"$out" || fail "QEMU reports a lockup"
grep -q "^mps2: HardFault" <<<"$out" || fail "no HardFault report"
grep -Eq "pc 0x[0-9a-f]{8}" <<<"$out" || fail "no stacked pc"
grep -Eq "cfsr 0x[0-9a-f]{8}  hfsr 0x40000000" <<<"$out" || fail "no escalated fault status (HFSR FORCED)"
if [ "$kind" = bus ]; then
  grep -q "faulting bus address (bfar) 0x50000000" <<<"$out" || fail "no faulting address"
else
  grep -Eq "cfsr 0x00010000" <<<"$out" || fail "no UNDEFINSTR in CFSR"
fi
echo "run_fault: the $kind fault was reported"
