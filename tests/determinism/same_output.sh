#!/usr/bin/env bash
# Runs the host build's program and the cross build's (under its emulator) and fails unless they
# print the same lines: the integer paths give the same bits on every architecture.
# Usage: same_output.sh HOST_PROGRAM [ARGUMENTS...] -- EMULATOR... CROSS_PROGRAM [ARGUMENTS...]
set -euo pipefail
host=("$1")
shift
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
  host+=("$1")
  shift
done
[ "$#" -gt 0 ] && shift
if [ ! -x "${host[0]}" ]; then
  echo "same_output: ${host[0]} is missing: build the host first (cmake --build build)" >&2
  exit 1
fi
want=$(timeout 300 "${host[@]}")
got=$(timeout 600 "$@")
echo "host:  $want"
echo "cross: $got"
if [ "$want" != "$got" ]; then
  echo "same_output: the cross build differs from the host" >&2
  exit 1
fi
