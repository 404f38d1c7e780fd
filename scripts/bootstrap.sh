#!/usr/bin/env bash
# Installs the Debian packages spectrast needs, only those missing. Idempotent; run as root (or
# with sudo available). Everything the build, the tests, the demo and the benches use is here.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  libglm-dev libpng-dev liblcms2-dev colord-data
  nlohmann-json3-dev libopenexr-dev openexr libcli11-dev libtinyobjloader-dev libsdl2-dev
  sigrok-cli python3-jsonschema openimageio-tools xvfb xauth python3-matplotlib
  clang clang-format clang-tidy
  binutils
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user-static
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  libgpiod-dev libgpiod-dev:arm64 libgpiod-dev:armhf liblcms2-dev:arm64 liblcms2-dev:armhf
  libstdc++6:arm64 libstdc++6:armhf
  cpio kmod
  libosmesa6-dev
  libmeshoptimizer-dev
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
# The aarch64 and armhf board firmware link libgpiod statically from Debian's arm64 and armhf
# packages (multiarch), and the virtual board's kernel and busybox are downloaded as arm64 packages.
# The outputs are captured before grep -q reads them: under pipefail a writer killed by SIGPIPE
# when grep stops early would fail the pipeline at random.
foreign_archs=$(dpkg --print-foreign-architectures)
for arch in arm64 armhf; do
  if ! grep -qx "$arch" <<< "$foreign_archs"; then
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
  exit 0
fi

echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
