#!/usr/bin/env bash
# Sets up, builds the default preset, renders the default scene (TCS patches and gold, copper and
# aluminium spheres under D65) to out/ as EXR and PNG with its error against the reference, renders
# a textured glTF sample (scenes/textured-gltf.json), and runs the desktop simulator headless on
# the default board for a few frames.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p out
scene=scenes/tcs-metals-d65.json
./build/apps/spectrast render "$scene" -o out/default.exr --png out/default.png --xyz --explain \
  --error-vs-reference
./build/apps/spectrast render scenes/textured-gltf.json -o out/textured-gltf.exr \
  --png out/textured-gltf.png
./build/apps/spectrast-sim --board boards/host-sim.json "$scene" --frames 10 --headless \
  --fb out/host-sim.fb --snapshot out/host-sim.png --vcd out/host-sim.vcd
echo "demo: wrote out/default.exr, out/default.png (sRGB preview), out/textured-gltf.png (a"
echo "      textured glTF sample), out/host-sim.png (what the simulated RGB565 display shows) and"
echo "      out/host-sim.vcd (its GPIO lines)"
