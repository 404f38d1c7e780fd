#!/usr/bin/env bash
# Every program answers --version with its name, the project's version and the source revision,
# and exits 0.
#   version_check.sh VERSION PROGRAM...
set -euo pipefail
version="$1"
shift
for program in "$@"; do
  name=$(basename "$program")
  out=$("$program" --version)
  echo "$out"
  [[ "$out" =~ ^"$name $version ("[0-9a-z-]+")" ]] ||
    { echo "version_check: $name printed \"$out\"" >&2; exit 1; }
done
