#!/usr/bin/env bash
# The EXR files spectrast writes read back in third-party tools: exrheader (OpenEXR) lists every
# channel and attribute; oiiotool (OpenImageIO) reads every pixel of every channel.
set -euo pipefail
spectrast="$1"
src="$2"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$spectrast" render "$src/scenes/lasers.json" -o "$out/all.exr" --width 64 --height 48 --spectral sampled:8 \
  --xyz --spectral-channels --aov depth,primid --quiet
header=$(exrheader "$out/all.exr")
for expect in 'R, 16-bit floating-point' 'XYZ.Y, 32-bit floating-point' 'Z, 32-bit floating-point' \
              'primid, 32-bit unsigned integer' 'S0.532,000000nm, 32-bit floating-point' \
              'spectralLayoutVersion (type string): "1.0"' 'emissiveUnits (type string): "W.m^-2.sr^-1"' \
              'chromaticities (type chromaticities)'; do
  grep -qF "$expect" <<<"$header" || { echo "exrheader does not show: $expect" >&2; echo "$header" >&2; exit 1; }
done
echo "exrheader: every channel and attribute present"
info=$(oiiotool --info -v "$out/all.exr")
grep -qE '64 x +48' <<<"$info" || { echo "oiiotool: wrong size" >&2; echo "$info" >&2; exit 1; }
grep -qF 'S0.532,000000nm' <<<"$info" || { echo "oiiotool: no spectral channel" >&2; exit 1; }
stats=$(oiiotool --stats "$out/all.exr")
grep -q 'Stats NanCount: 0 0 0' <<<"$stats" || { echo "oiiotool could not read the pixels" >&2; echo "$stats" >&2; exit 1; }
echo "oiiotool: read every pixel ($(grep -c '' <<<"$stats") lines of statistics)"
