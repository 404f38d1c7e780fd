#!/bin/sh
# The simulator headless for many frames with its resident memory and open file descriptors
# sampled throughout: both must stay flat after a warm-up.
#   sim_memory_flat.sh SPECTRAST_SIM SOURCE_DIR WORK_DIR [FRAMES]
set -eu
sim=$1
src=$2
work=$3
frames=${4:-10000}
rm -rf "$work"
mkdir -p "$work"
"$sim" --board "$src/boards/host-sim.json" --headless --frames "$frames" --fb "$work/sim.fb" \
  "$src/scenes/mcu-sequence.json" >"$work/sim.txt" 2>&1 &
pid=$!
: >"$work/samples.txt"
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  fds=$(ls "/proc/$pid/fd" 2>/dev/null | wc -l)
  [ -n "$rss" ] && echo "$rss $fds" >>"$work/samples.txt"
  sleep 1
done
wait "$pid" || {
  cat "$work/sim.txt"
  exit 1
}
cat "$work/sim.txt"
# The first tenth of the samples (at least 2) is warm-up: the scene's plan, the first frames.
awk -v out="$work" '
  { rss[NR] = $1; fd[NR] = $2 }
  END {
    if (NR < 10) { print "sim_memory_flat: only " NR " samples"; exit 1 }
    skip = int(NR / 10); if (skip < 2) skip = 2
    lo = hi = rss[skip + 1]; flo = fhi = fd[skip + 1]
    for (i = skip + 1; i <= NR; ++i) {
      if (rss[i] < lo) lo = rss[i]; if (rss[i] > hi) hi = rss[i]
      if (fd[i] < flo) flo = fd[i]; if (fd[i] > fhi) fhi = fd[i]
    }
    printf "sim_memory_flat: %d samples after warm-up: RSS %d..%d KiB (%d KiB apart), open fds %d..%d\n", NR - skip, lo, hi, hi - lo, flo, fhi
    if (hi - lo > 512 || fhi != flo) { print "sim_memory_flat: not flat"; exit 1 }
  }' "$work/samples.txt"
