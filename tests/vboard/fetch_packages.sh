#!/usr/bin/env bash
# Downloads what the virtual board boots (Debian's arm64 kernel and busybox-static), once, into
# the cache that tests/vboard/vboard.sh reads, so the test itself needs no network. Run by
# scripts/bootstrap.sh --all. Idempotent: packages already there are kept.
#   fetch_packages.sh [CACHE]   (default $SPECTRAST_VBOARD_CACHE, else ~/.cache/spectrast/vboard)
set -euo pipefail
cache="${1:-${SPECTRAST_VBOARD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/spectrast/vboard}}"
die() { echo "fetch_packages: $*" >&2; exit 1; }
mkdir -p "$cache"
# Whole outputs are captured before matching: under pipefail a reader that stops early kills the
# writer with SIGPIPE and fails the pipeline at random.
kdeps=$(timeout 120 apt-cache depends linux-image-arm64:arm64) ||
  die "apt-cache knows no linux-image-arm64:arm64 (dpkg --add-architecture arm64 && apt-get update)"
kpkg=$(awk '/Depends: linux-image-6/ && !found {sub(/:.*/, "", $2); print $2; found = 1}' <<< "$kdeps")
[ -n "$kpkg" ] || die "cannot resolve linux-image-arm64's kernel package (apt-get update?)"
fetch() {  # fetch PACKAGE:ARCH ROLE: PACKAGE's .deb in the cache, linked as ROLE.deb
  local name=${1%%:*} debs
  debs=("$cache/${name}_"*_arm64.deb)
  if [ ! -f "${debs[0]}" ]; then
    (cd "$cache" && timeout 900 apt-get -q -o APT::Sandbox::User=root download "$1" > /dev/null) ||
      die "apt-get download $1 failed"
    debs=("$cache/${name}_"*_arm64.deb)
    [ -f "${debs[0]}" ] || die "apt-get download $1 left no .deb in $cache"
  fi
  ln -sf "$(basename "${debs[0]}")" "$cache/$2.deb"
  echo "fetch_packages: $2: $(basename "${debs[0]}")"
}
fetch "$kpkg:arm64" kernel
fetch busybox-static:arm64 busybox
echo "${kpkg#linux-image-}" > "$cache/kernel-version"
