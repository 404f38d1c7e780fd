#!/bin/sh
# Large frames within their stated memory, and a clear error where the process has too little:
# a 4096x4096 frame at 4x MSAA and a 5-million-triangle mesh (scenes/soak/), each rendered with
# its peak resident memory measured against the bound docs/performance.md states, then again
# under an address-space limit below what it needs: exit 1, an error that says so, no file.
#   large_frames.sh SPECTRAST SOURCE_DIR WORK_DIR
set -eu
spectrast=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
check() {  # scene, bound in MiB, a limit in MiB it does not fit
  name=$1
  bound=$2
  limit=$3
  /usr/bin/time -f "%M" -o "$work/$name.rss" "$spectrast" render "$src/scenes/soak/$name.json" \
    -o "$work/$name.exr" --quiet
  kib=$(tail -1 "$work/$name.rss")
  echo "large_frames: $name: peak RSS $((kib / 1024)) MiB (stated bound $bound MiB)"
  [ "$((kib / 1024))" -le "$bound" ]
  if (ulimit -v $((limit * 1024)) && "$spectrast" render "$src/scenes/soak/$name.json" \
      -o "$work/$name-limited.exr" --quiet) 2>"$work/$name.err"; then
    echo "large_frames: $name rendered within $limit MiB of address space"
    exit 1
  fi
  cat "$work/$name.err"
  grep -q "out of memory while rendering" "$work/$name.err"
  if ls "$work/$name-limited.exr"* >/dev/null 2>&1; then
    echo "large_frames: a file was left behind"
    exit 1
  fi
}
check msaa-4096 768 400
check mesh-5m 2048 800
