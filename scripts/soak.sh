#!/usr/bin/env bash
# The soak runs (tests/soak/, a few minutes, not part of scripts/test.sh): the simulator headless
# for 10,000 frames with its memory and file descriptors sampled, the board program with its
# tearing-effect input never arriving, and frames of 4096x4096 at 4x MSAA and of a 5-million-
# triangle mesh against their stated memory. Prints each run's figures.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh --all
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
ctest --preset soak -V | grep -E "^[0-9]+: (sim_memory_flat|board_te_missing|large_frames|spectrast-board: the)|tests passed|Failed"
