#!/usr/bin/env bash
# docs/embedding.md names the firmware component's sources: exactly runtime/component_sources.txt,
# in its order, so a firmware team that copies the list builds what the project builds.
set -euo pipefail
root="$1"
listed=$(tr '\n' ' ' <"${root}/runtime/component_sources.txt" | xargs)
# The first fenced block after the sentence that names the list.
documented=$(awk '/files of `runtime\/component_sources.txt`/ { found = 1 }
                  found && /^```/ { if (inside) exit; inside = 1; next }
                  inside { print }' "${root}/docs/embedding.md" | tr '\n' ' ' | xargs)
if [ "${listed}" != "${documented}" ]; then
  echo "docs/embedding.md lists: ${documented:-nothing}" >&2
  echo "runtime/component_sources.txt: ${listed}" >&2
  exit 1
fi
