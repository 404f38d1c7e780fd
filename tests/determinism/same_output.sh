#!/usr/bin/env bash
# Runs the host build's program and the cross build's (under its emulator) and fails unless they
# print the same lines: the integer paths give the same bits on every architecture.
# Usage: same_output.sh HOST_PROGRAM -- EMULATOR... CROSS_PROGRAM
set -euo pipefail
host="$1"
shift
[ "$1" = "--" ] && shift
if [ ! -x "$host" ]; then
  echo "same_output: $host is missing: build the host first (cmake --build build)" >&2
  exit 1
fi
want=$(timeout 300 "$host")
got=$(timeout 600 "$@")
echo "host:  $want"
echo "cross: $got"
if [ "$want" != "$got" ]; then
  echo "same_output: the cross build differs from the host" >&2
  exit 1
fi
