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
for tool in qemu-system-aarch64 cpio gzip modprobe dpkg python3; do
  command -v "$tool" > /dev/null || die "$tool is missing; scripts/bootstrap.sh --all installs it"
done
mkdir -p "$work"

# 1. Kernel and busybox from Debian, downloaded by scripts/bootstrap.sh --all
# (tests/vboard/fetch_packages.sh): the test itself needs no network.
cache="${SPECTRAST_VBOARD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/spectrast/vboard}"
for f in kernel.deb busybox.deb kernel-version; do
  [ -e "$cache/$f" ] || die "$cache/$f is missing: run scripts/bootstrap.sh --all (or tests/vboard/fetch_packages.sh), which downloads the virtual board's kernel and busybox"
done
kdeb="$cache/kernel.deb"
bdeb="$cache/busybox.deb"
kver=$(cat "$cache/kernel-version")
echo "vboard: kernel $(readlink "$kdeb"), $(readlink "$bdeb")"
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
