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
  # The fixed-point tiers refuse hemisphere and ambient lights (float modes only), by name.
  domes=$(grep -cE '"type": *"(hemisphere|ambient)"' "$scene" || true)
  if [ "$domes" != 0 ]; then
    if msg=$("$spectrast" render "$scene" -o "$out/$name.exr" --width 80 --height 60 \
      --spectral baked --numeric fixed --quiet 2>&1); then
      echo "$name: the fixed tiers took a hemisphere or ambient light" >&2
      exit 1
    fi
    case "$msg" in *"the fixed-point tiers take directional, point and spot lights"*) ;;
      *) echo "$name: unexpected refusal: $msg" >&2; exit 1 ;; esac
  fi
  for mode in reference sampled:4 baked; do
    for numeric in float fixed; do
      [ "$mode" = reference ] && [ "$numeric" = fixed ] && continue
      [ "$domes" != 0 ] && [ "$numeric" = fixed ] && continue
      "$spectrast" render "$scene" -o "$out/$name.exr" --width 80 --height 60 --spectral "$mode" \
        --numeric "$numeric" --quiet
      [ -s "$out/$name.exr" ] || { echo "no output for $name $mode $numeric" >&2; exit 1; }
    done
  done
  echo "rendered: $name"
done
