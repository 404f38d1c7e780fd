#!/bin/busybox sh
# /init of the virtual board's initramfs: mount the kernel's file systems, load the display
# driver, wait (bounded) for /dev/fb0, run the firmware, then wait for the host's screendump.
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
for m in $(cat /etc/modules-order); do insmod "/lib/modules/$m" || echo "VBOARD: insmod $m failed"; done
i=0
while [ ! -e /dev/fb0 ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
echo "VBOARD: fb $(cat /proc/fb | tr '\n' ' ')"
ls /dev/gpiochip* > /dev/null 2>&1 || echo "VBOARD: no GPIO chips"
/spectrast-board /board.json --still --frames "$(cat /etc/frames)" --check-gpio-errors
echo "VBOARD: firmware exit $?"
echo "VBOARD: READY"
sleep 120
echo "VBOARD: host did not quit; powering off"
poweroff -f
