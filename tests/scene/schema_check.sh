#!/usr/bin/env bash
# Every example scene validates against scenes/scene.schema.json, and a broken one does not.
set -euo pipefail
src="$1"
for scene in "$src"/scenes/*.json "$src"/scenes/boards/*.json; do
  case "$scene" in *.schema.json) continue ;; esac
  /usr/bin/python3 -m jsonschema -i "$scene" "$src/scenes/scene.schema.json"
  echo "valid: $(basename "$scene")"
done
bad=$(mktemp)
trap 'rm -f "$bad"' EXIT
echo '{"lights": [{"direction": [0, 0, -1], "spectrum": "CIE-D66"}], "materials": {}, "objects": []}' > "$bad"
if /usr/bin/python3 -m jsonschema -i "$bad" "$src/scenes/scene.schema.json" 2>/dev/null; then
  echo "schema accepted an unknown spectrum name" >&2
  exit 1
fi
echo "schema rejects an unknown spectrum name"
