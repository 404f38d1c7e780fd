#!/usr/bin/env bash
# Every example scene renders (small) in every mode and number format it supports.
set -euo pipefail
spectrast="$1"
src="$2"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for scene in "$src"/scenes/*.json; do
  case "$scene" in *.schema.json) continue ;; esac
  name=$(basename "$scene" .json)
  for mode in reference sampled:4 baked; do
    for numeric in float fixed; do
      [ "$mode" = reference ] && [ "$numeric" = fixed ] && continue
      # Textures are not in the fixed-point tiers yet: the renderer refuses them, naming the
      # material (checked here too).
      if [ "$numeric" = fixed ] && grep -q '"texture"' "$scene"; then
        if "$spectrast" render "$scene" -o "$out/$name.exr" --width 80 --height 60 \
          --spectral "$mode" --numeric fixed --quiet 2> "$out/err"; then
          echo "$name: a textured scene rendered in fixed point" >&2
          exit 1
        fi
        grep -q "has a texture, which the fixed-point tiers do not take yet" "$out/err"
        continue
      fi
      "$spectrast" render "$scene" -o "$out/$name.exr" --width 80 --height 60 --spectral "$mode" \
        --numeric "$numeric" --quiet
      [ -s "$out/$name.exr" ] || { echo "no output for $name $mode $numeric" >&2; exit 1; }
    done
  done
  echo "rendered: $name"
done
