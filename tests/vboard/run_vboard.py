#!/usr/bin/env python3
"""Boots the virtual board under qemu-system-aarch64 (TCG), waits for the firmware to finish,
takes a QMP screendump, quits QEMU, and checks: the screendump equals the host's firmware-component frame of the
same board pixel for pixel, each frame pulsed the PL061's frame-done and frame-start lines once
(QEMU's pl061_set_output trace), and the firmware's GPIO error checks were refused.
Every wait is bounded; QEMU is killed by process group on any timeout. No network: -nic none,
QMP on a UNIX socket."""
import argparse, json, os, re, signal, socket, subprocess, sys, time

T0 = time.monotonic()


def log(*a):
    print("[vboard %6.1fs]" % (time.monotonic() - T0), *a, flush=True)


class Qmp:
    def __init__(self, path, timeout):
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.sock.settimeout(timeout)
        self.sock.connect(path)
        self.buf = b""
        self.read()  # greeting
        self.call("qmp_capabilities")

    def read(self):
        while b"\n" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise EOFError("QMP closed")
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return json.loads(line)

    def call(self, name, **args):
        self.sock.sendall(json.dumps({"execute": name, "arguments": args}).encode() + b"\n")
        while True:
            reply = self.read()
            if "return" in reply or "error" in reply:
                return reply


def read_ppm(path):
    data = open(path, "rb").read()
    m = re.match(rb"P6\s+(\d+)\s+(\d+)\s+(\d+)\s", data)
    if not m:
        raise ValueError("%s: not a binary PPM" % path)
    w, h, _ = map(int, m.groups())
    return w, h, data[m.end():m.end() + w * h * 3]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--kernel", required=True)
    ap.add_argument("--initrd", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--expected-tool", required=True)
    ap.add_argument("--frames", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=300)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    serial, qmp, trace = (os.path.join(a.out, n) for n in ("serial.log", "qmp.sock", "trace.log"))
    shot, want = os.path.join(a.out, "screendump.ppm"), os.path.join(a.out, "expected.ppm")
    for p in (serial, qmp, trace, shot, want):
        if os.path.exists(p):
            os.unlink(p)
    cmd = ["qemu-system-aarch64", "-M", "virt", "-cpu", "cortex-a53", "-accel", "tcg", "-m", "512M",
           "-smp", "1", "-no-reboot", "-display", "none", "-monitor", "none", "-nic", "none",
           "-qmp", "unix:%s,server=on,wait=off" % qmp, "-serial", "file:%s" % serial,
           "-device", "bochs-display,romfile=", "-kernel", a.kernel, "-initrd", a.initrd,
           "-append", "console=ttyAMA0 panic=-1 loglevel=4 vt.global_cursor_default=0",
           "-trace", "pl061_set_output", "-D", trace]
    log(" ".join(cmd))
    qemu = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, start_new_session=True)
    ready = False
    try:
        deadline = time.monotonic() + a.timeout
        while time.monotonic() < deadline and qemu.poll() is None:
            text = open(serial, errors="replace").read() if os.path.exists(serial) else ""
            if "VBOARD: READY" in text:
                ready = True
                break
            if "Kernel panic" in text:
                break
            time.sleep(0.2)
        if ready:
            q = Qmp(qmp, 30)
            log("screendump:", q.call("screendump", filename=os.path.abspath(shot)))
            try:
                q.call("quit")
            except (EOFError, OSError):
                pass
        else:
            log("FAIL: the guest did not get ready within %.0f s (QEMU %s)" %
                (a.timeout, "running" if qemu.poll() is None else "exited %s" % qemu.returncode))
    finally:
        try:
            qemu.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(qemu.pid, signal.SIGKILL)
            qemu.wait()
    text = open(serial, errors="replace").read() if os.path.exists(serial) else ""
    for line in text.splitlines():
        if re.match(r"(VBOARD|FRAME|GPIO-CHECK|FB-LAYOUT|spectrast-board)", line):
            print("  guest: " + line)
    if not ready:
        print(text[-3000:])
        return 2
    ok = True

    def check(cond, what):
        nonlocal ok
        log(("ok   " if cond else "FAIL ") + what)
        ok &= bool(cond)

    check("VBOARD: firmware exit 0" in text, "the firmware exited 0")
    hashes = re.findall(r"^FRAME \d+ \S+ hash (\w+)", text, re.M)
    check(len(hashes) == a.frames and len(set(hashes)) == 1,
          "%d frames rendered, one hash: %s" % (len(hashes), sorted(set(hashes))))
    check("GPIO-CHECK 4 of 4 refused" in text, "busy line, missing chip, bad offset, unknown name refused")
    m = re.search(r"^FB-LAYOUT (\d+) (\d+) (\d+) (\d+) (\d+) (\d+) (\d+) (\d+) (\d+)$", text, re.M)
    check(m is not None, "the guest reported /dev/fb0's layout")
    if m is None:
        return 1
    subprocess.run([a.expected_tool, want] + list(m.groups()), check=True, timeout=300)
    w, h, got = read_ppm(shot)
    ew, eh, exp = read_ppm(want)
    check((w, h) == (ew, eh), "screendump %dx%d, expected %dx%d" % (w, h, ew, eh))
    if (w, h) == (ew, eh):
        differ = sum(1 for i in range(0, len(got), 3) if got[i:i + 3] != exp[i:i + 3])
        check(differ == 0, "screendump equals the host's firmware-component frame (%d of %d pixels differ)" % (differ, w * h))
    # QEMU 7.2: "pl061_set_output <id> setting output <line> to <level>"
    events = re.findall(r"pl061_set_output.*? setting output (\d+) to (-?\d+)",
                        open(trace).read() if os.path.exists(trace) else "")
    for line, role in (("0", "frame_done"), ("1", "frame_start")):
        levels = [lvl for ln, lvl in events if ln == line]
        rises = sum(1 for prev, cur in zip(["0"] + levels, levels) if prev != "1" and cur == "1")
        check(rises == a.frames, "%s (PL061 line %s): %d pulses in QEMU's trace" % (role, line, rises))
    log("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
