#!/usr/bin/env python3
"""Where a bare-metal image's instructions go, per function, on QEMU's MPS2 boards.

QEMU logs every translation block it translates (-d in_asm: its instructions) and, with block
chaining off, every block it executes (-d exec,nochain). Executions times block length, summed
per symbol of the image (nm), is an exact instruction profile of the whole run: no sampling, and
the same on every machine. The log goes through a FIFO, so nothing large touches the disk.

  bench/mps2_profile.py build-cortex-m7/boards/mps2/firmware_mps2_budget.elf [--board mps2-an500]
      [--blocks NAME]   also the hottest blocks of the functions whose name contains NAME
      [--block-count N] how many of them (12)
"""
import argparse
import bisect
import collections
import os
import re
import subprocess
import sys
import tempfile
import threading

TRACE = re.compile(r"\[[0-9a-f]+/([0-9a-f]+)/")


def read_log(path, executed, length):
    in_block, start, count = False, None, 0
    with open(path, errors="replace") as log:
        for line in log:
            if line.startswith("Trace"):
                m = TRACE.search(line)
                if m:
                    executed[int(m.group(1), 16)] += 1
            elif line.startswith("IN:"):
                in_block, start, count = True, None, 0
            elif in_block:
                if line.startswith("0x"):
                    if start is None:
                        start = int(line.split(":")[0], 16)
                    count += 1
                elif not line.strip():
                    if start is not None:
                        length[start] = count
                    in_block = False


def symbols(nm, elf):
    out = subprocess.run([nm, "-C", "-n", "-S", elf], check=True, capture_output=True, text=True)
    table = []
    for line in out.stdout.splitlines():
        parts = line.split(None, 3)
        if len(parts) == 4 and parts[2] in "tTwW":
            table.append((int(parts[0], 16), int(parts[1], 16), parts[3]))
    table.sort()
    return table


class Symbols:
    """The image's functions by address (nm -n -S), to find the one a block starts in."""

    def __init__(self, nm, elf):
        self.table = symbols(nm, elf)
        self.starts = [s[0] for s in self.table]

    def name_at(self, pc):
        i = bisect.bisect_right(self.starts, pc) - 1
        inside = i >= 0 and pc < self.table[i][0] + max(self.table[i][1], 1)
        return self.table[i][2] if inside else "?"


def short(name):
    for noise in ("spectrast::", "(anonymous namespace)::", "spectral::fixed::"):
        name = name.replace(noise, "")
    return name if len(name) <= 100 else name[:97] + "..."


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("elf")
    ap.add_argument("--board", default="mps2-an500")
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    ap.add_argument("--objdump", default="arm-none-eabi-objdump")
    ap.add_argument("--top", type=int, default=15)
    ap.add_argument("--timeout", type=int, default=900)
    ap.add_argument("--blocks", help="list the hottest blocks of functions containing this")
    ap.add_argument("--block-count", type=int, default=12, help="how many blocks --blocks lists")
    a = ap.parse_args()
    if not os.path.exists(a.elf):
        sys.exit(f"mps2_profile: {a.elf} is missing: build the cortex-m3 or cortex-m7 preset")
    executed, length = collections.Counter(), {}
    with tempfile.TemporaryDirectory() as tmp:
        fifo = os.path.join(tmp, "qemu.log")
        os.mkfifo(fifo)
        reader = threading.Thread(target=read_log, args=(fifo, executed, length))
        reader.start()
        run = subprocess.run(
            [a.qemu, "-M", a.board, "-nographic", "-monitor", "none", "-serial", "null",
             "-semihosting-config", "enable=on,target=native", "-icount", "shift=0",
             "-d", "in_asm,exec,nochain", "-D", fifo, "-kernel", a.elf],
            capture_output=True, text=True, timeout=a.timeout)
        reader.join(timeout=60)
    if run.returncode != 0:
        sys.exit(f"mps2_profile: {a.board} exited with {run.returncode}:\n{run.stdout}{run.stderr}")
    syms = Symbols(a.nm, a.elf)
    per = collections.Counter()
    for pc, times in executed.items():
        per[short(syms.name_at(pc & ~1))] += times * length.get(pc, 0)  # & ~1: Thumb
    total = sum(per.values())
    print(run.stdout.strip())
    print(f"\n| instructions | share | function ({a.board}, whole run) |\n|---:|---:|---|")
    for name, n in per.most_common(a.top):
        print(f"| {n:,} | {100.0 * n / total:.1f}% | `{name}` |")
    print(f"| {total:,} | 100% | total |")
    if a.blocks:
        hot_blocks(a, syms, executed, length, a.block_count)


def hot_blocks(a, syms, executed, length, count):
    rows = []
    for pc, times in executed.items():
        if a.blocks in syms.name_at(pc & ~1):
            rows.append((times * length.get(pc, 0), pc & ~1, times, length.get(pc, 0)))
    rows.sort(reverse=True)
    for work, pc, times, n in rows[:count]:
        print(f"\nblock 0x{pc:x}: {times:,} runs x {n} instructions = {work:,}")
        # At most 4 bytes an instruction: the block lies inside [pc, pc + 4n).
        dis = subprocess.run([a.objdump, "-d", "-C", f"--start-address={pc}",
                              f"--stop-address={pc + 4 * n}", a.elf], capture_output=True, text=True)
        print("\n".join([l for l in dis.stdout.splitlines() if ":\t" in l][:n]))


if __name__ == "__main__":
    main()
