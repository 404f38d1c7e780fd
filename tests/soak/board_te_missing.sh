#!/bin/sh
# The board program with its tearing-effect input never arriving (a simulated line that never
# pulses): every frame is still presented, after its timeout, and the misses are counted.
#   board_te_missing.sh SPECTRAST_BOARD WORK_DIR [FRAMES]
set -eu
board=$1
work=$2
frames=${3:-1000}
rm -rf "$work"
mkdir -p "$work"
cat >"$work/profile.json" <<JSON
{"name": "te-missing",
 "display": {"width": 320, "height": 240, "format": "RGB565", "device": "$work/display.fb"},
 "gpio": {"frame_start": {"chip": "sim", "name": "fs"}, "frame_done": {"chip": "sim", "name": "fd"},
          "tearing_effect": {"chip": "sim", "name": "te"}, "te_period_us": 0, "te_timeout_ms": 5}}
JSON
start=$(date +%s)
"$board" "$work/profile.json" --frames "$frames" >"$work/board.txt" 2>&1 || {
  tail -5 "$work/board.txt"
  exit 1
}
seconds=$(($(date +%s) - start))
presented=$(grep -c "^FRAME .* te-timeout$" "$work/board.txt" || true)
tail -2 "$work/board.txt"
echo "board_te_missing: $presented of $frames frames presented after a tearing-effect timeout, in $seconds s"
[ "$presented" -eq "$frames" ]
grep -q "timed out on $frames of $frames frames" "$work/board.txt"
