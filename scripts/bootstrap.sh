#!/usr/bin/env bash
# Installs the Debian packages spectrast needs, only those missing. Idempotent; run as root (or
# with sudo available).
#   bootstrap.sh          what the host build and the demo need (scripts/demo.sh)
#   bootstrap.sh --all    that and what the whole test run needs (scripts/test.sh): the cross
#                         toolchains and emulators (about 3 GB), the test tools, and the virtual
#                         board's Debian kernel and busybox, downloaded here so the tests need no
#                         network (tests/vboard/fetch_packages.sh)
set -euo pipefail
all=0
[ "${1:-}" = "--all" ] && all=1

packages=(
  build-essential cmake pkg-config git
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  libglm-dev libpng-dev libjpeg-dev liblcms2-dev colord-data
  nlohmann-json3-dev libopenexr-dev openexr libcli11-dev libtinyobjloader-dev libsdl2-dev
  libgpiod-dev libosmesa6-dev libmeshoptimizer-dev libtinygltf-dev
)
if [ "$all" = 1 ]; then
  packages+=(
    sigrok-cli python3-jsonschema openimageio-tools xvfb xauth python3-matplotlib
    clang clang-format clang-tidy
    binutils
    g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user-static
    gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
    libgpiod-dev:arm64 libgpiod-dev:armhf liblcms2-dev:arm64 liblcms2-dev:armhf
    libstdc++6:arm64 libstdc++6:armhf
    cpio kmod
    valgrind assimp-utils assimp-testmodels
  )
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
# The aarch64 and armhf board firmware link libgpiod statically from Debian's arm64 and armhf
# packages (multiarch), and the virtual board's kernel and busybox are downloaded as arm64 packages.
# The outputs are captured before grep -q reads them: under pipefail a writer killed by SIGPIPE
# when grep stops early would fail the pipeline at random.
foreign_archs=$(dpkg --print-foreign-architectures)
for arch in arm64 armhf; do
  if [ "$all" = 1 ] && ! grep -qx "$arch" <<< "$foreign_archs"; then
    $SUDO dpkg --add-architecture "$arch"
    added_arch=1
  fi
done

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2> /dev/null || true)
  # A multiarch package installed for several architectures prints one status per architecture.
  if [[ "$status" != *"install ok installed"* ]]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ] && [ -z "${added_arch:-}" ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
else
  echo "bootstrap: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  if [ ${#missing[@]} -gt 0 ]; then
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
fi
if [ "$all" = 1 ]; then
  "$(dirname "$0")/../tests/vboard/fetch_packages.sh"
fi
