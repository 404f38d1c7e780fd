#!/usr/bin/env bash
# The simulator opens a real SDL2 window on a desktop: here a virtual X server (Xvfb). Every
# wait is bounded by timeout.
set -euo pipefail
sim="$1"
src="$2"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
log=$(timeout 120 xvfb-run -a -s "-screen 0 800x600x24" "$sim" --board "$src/boards/host-sim.json" \
  "$src/scenes/screen-space.json" --frames 3 --snapshot "$out/window.png" 2>&1)
echo "$log"
grep -q "SDL2 window" <<<"$log" || { echo "the simulator did not open a window" >&2; exit 1; }
[ -s "$out/window.png" ] || { echo "no snapshot" >&2; exit 1; }
