#!/usr/bin/env bash
# The virtual board: boots Debian's arm64 kernel under qemu-system-aarch64 -M virt -cpu cortex-a53
# with an initramfs holding the aarch64 firmware (spectrast-board, static), which renders frames
# into /dev/fb0 (bochs-display) and drives the PL061's lines 0 (frame done) and 1 (frame start).
# The host then takes a QMP screendump and checks it, pixel for pixel, against the frame the host
# renders, and counts the pulses in QEMU's pl061_set_output trace.
# Packages come from Debian with apt-get download and are cached in WORK/dl. Every step has a
# timeout.
# Usage: vboard.sh AARCH64_BOARD_BINARY EXPECTED_SCREEN_TOOL SOURCE_DIR WORK [FRAMES]
set -euo pipefail
board_bin="$1"
expected_tool="$2"
src="$3"
work="$4"
frames="${5:-3}"
die() { echo "vboard: $*" >&2; exit 1; }
[ -x "$board_bin" ] || die "$board_bin is missing: build the aarch64 preset (cmake --preset aarch64 && cmake --build --preset aarch64)"
for tool in qemu-system-aarch64 cpio gzip modprobe apt-get dpkg python3; do
  command -v "$tool" > /dev/null || die "$tool is missing; scripts/bootstrap.sh installs it"
done
# Whole outputs are captured before matching: under pipefail, a reader that stops early (grep -q,
# head, awk exit) kills the writer with SIGPIPE and fails the pipeline at random.
foreign_archs=$(dpkg --print-foreign-architectures)
grep -qx arm64 <<< "$foreign_archs" || die "dpkg has no arm64 architecture; scripts/bootstrap.sh adds it"
mkdir -p "$work/dl"

# 1. Kernel and busybox from Debian (downloaded once, kept in dl/).
kdeps=$(timeout 120 apt-cache depends linux-image-arm64:arm64)
kpkg=$(awk '/Depends: linux-image-6/ && !found {sub(/:.*/, "", $2); print $2; found = 1}' <<< "$kdeps")
[ -n "$kpkg" ] || die "cannot resolve linux-image-arm64 (apt-get update?)"
kver=${kpkg#linux-image-}
fetch() {  # fetch PACKAGE:ARCH -> path of its .deb in dl/
  local name=${1%%:*} debs
  debs=("$work/dl/${name}_"*_arm64.deb)
  if [ ! -f "${debs[0]}" ]; then
    (cd "$work/dl" && timeout 900 apt-get -q -o APT::Sandbox::User=root download "$1" > /dev/null) || die "apt-get download $1 failed"
    debs=("$work/dl/${name}_"*_arm64.deb)
    [ -f "${debs[0]}" ] || die "apt-get download $1 left no .deb in $work/dl"
  fi
  echo "${debs[0]}"
}
kdeb=$(fetch "$kpkg:arm64")
bdeb=$(fetch busybox-static:arm64)
echo "vboard: kernel $(basename "$kdeb"), $(basename "$bdeb")"
rm -rf "$work/kernel" "$work/busybox" "$work/root"
timeout 300 dpkg -x "$kdeb" "$work/kernel"
timeout 120 dpkg -x "$bdeb" "$work/busybox"

# 2. The initramfs: busybox, the firmware, the board profile, the display driver and its deps.
root="$work/root"
mkdir -p "$root"/{bin,proc,sys,dev,etc,lib/modules}
cp "$work/busybox/bin/busybox" "$root/bin/busybox"
cp "$board_bin" "$root/spectrast-board"
cp "$src/boards/qemu-virt-a53.json" "$root/board.json"
cp "$src/tests/vboard/guest_init.sh" "$root/init"
chmod 755 "$root/init" "$root/bin/busybox" "$root/spectrast-board"
echo "$frames" > "$root/etc/frames"
: > "$root/etc/modules-order"
kroot="$work/kernel"
depmod -b "$kroot" "$kver"
modprobe -d "$kroot" -S "$kver" --show-depends bochs | while read -r kw path _; do
  [ "$kw" = insmod ] || continue
  rel=${path#"$kroot/lib/modules/$kver/"}
  mkdir -p "$root/lib/modules/$(dirname "$rel")"
  cp "$path" "$root/lib/modules/$rel"
  echo "$rel" >> "$root/etc/modules-order"
done
(cd "$root" && find . -print0 | cpio --null -o -H newc --owner=0:0 --quiet) | gzip -1 > "$work/initramfs.cpio.gz"

# 3. Boot, screendump, checks.
timeout --kill-after=15 400 python3 "$src/tests/vboard/run_vboard.py" \
  --kernel "$kroot/boot/vmlinuz-$kver" --initrd "$work/initramfs.cpio.gz" --out "$work/out" \
  --expected-tool "$expected_tool" --frames "$frames"
