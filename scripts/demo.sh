#!/usr/bin/env bash
# Sets up, builds the default preset and runs the main job on the built-in default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p out
./build/apps/spectrast-raster-demo out/raster-demo.png
echo "demo: wrote out/raster-demo.png"
