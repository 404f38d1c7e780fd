#!/usr/bin/env bash
# Every program's exit codes are the documented ones (README, "Exit codes"): 0 done, 1 bad input
# or a failure while running, 2 a usage error.
#   exit_codes.sh SPECTRAST SPECTRAST_SIM SPECTRAST_BOARD PACK_ASSETS WORK
set -uo pipefail
spectrast="$1" sim="$2" board="$3" pack="$4" work="$5"
mkdir -p "$work"
failed=0
expect() {  # expect CODE COMMAND...
  local want="$1"
  shift
  "$@" > "$work/out.txt" 2>&1
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "exit_codes: '$*' exited $got, expected $want:" >&2
    cat "$work/out.txt" >&2
    failed=1
  fi
}
echo '{"lights": [' > "$work/bad.json"
expect 0 "$spectrast" --help
expect 2 "$spectrast" --no-such-option
expect 2 "$spectrast" render
expect 1 "$spectrast" render "$work/bad.json" -o "$work/x.exr"
expect 1 "$spectrast" render "$work/no-such-scene.json" -o "$work/x.exr"
expect 0 "$sim" --help
expect 2 "$sim" --board
expect 1 "$sim" --board "$work/bad.json" "$work/bad.json" --headless
expect 2 "$board"
expect 2 "$board" "$work/bad.json" --frames zero
expect 1 "$board" "$work/bad.json"
expect 2 "$pack"
expect 1 "$pack" "$work/bad.json" "$work/x.spak"
[ "$failed" = 0 ] && echo "exit_codes: every program gave the documented codes"
exit "$failed"
