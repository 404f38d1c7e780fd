#!/usr/bin/env python3
"""The figures README.md and docs/*.md quote, from one run of scripts/bench.sh.

A quoted figure is written in the Markdown as a span, <!--f:KEY-->value<!--/f-->, or a whole
table as a block of the same form; the comments do not render. scripts/bench.sh saves what each
measurement printed in a folder of raw outputs, and then:

  bench/figures.py collect RAW_DIR FIGURES.json   named figures from the raw outputs
  bench/figures.py write FIGURES.json             every span of README.md and docs/*.md
                                                  rewritten from them, and the file kept as
                                                  docs/figures.json (the run's record)
  bench/figures.py check                          every span equals docs/figures.json (a test:
                                                  docs that disagree with the run, or with each
                                                  other, fail it)

--root DIR (before the command) works on another tree's README.md and docs/ (tests use it).

Files are replaced by rename, so an error leaves them as they were.
"""
import json
import os
import re
import statistics
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SPAN = re.compile(r"<!--f:([A-Za-z0-9_.-]+)-->(.*?)<!--/f-->", re.S)
M7_GOAL = 20_000_000


def record_path():
    return os.path.join(ROOT, "docs", "figures.json")


def documents():
    out = [os.path.join(ROOT, "README.md")]
    docs = os.path.join(ROOT, "docs")
    out += sorted(os.path.join(docs, n) for n in os.listdir(docs) if n.endswith(".md"))
    return out


def grouped(n):
    return f"{n:,}"


def mega(n, places=1):
    return f"{n / 1e6:.{places}f} M"


def read(raw, name):
    path = os.path.join(raw, name)
    with open(path, encoding="utf-8") as f:
        return f.read()


def need(pattern, text, what):
    m = re.search(pattern, text)
    if not m:
        sys.exit(f"figures: {what}: no line matching {pattern!r}")
    return m


def sizes(text, what):
    """text, data and bss from arm-none-eabi-size's last line."""
    rows = [line.split() for line in text.splitlines() if line.strip()]
    for row in reversed(rows):
        if len(row) >= 3 and all(c.isdigit() for c in row[:3]):
            return int(row[0]), int(row[1]), int(row[2])
    sys.exit(f"figures: {what}: no arm-none-eabi-size line")


class RuntimeRun:
    """What a firmware component image printed over the sequence (boards/mps2/runtime_main.cpp):
    min, median and max instructions in strips, and each frame's hash, count, passes and
    meshlet submissions."""

    def __init__(self, text, what):
        m = need(r"instructions per frame \(strips\): min (\d+) median (\d+) max (\d+)", text,
                 what)
        self.min, self.median, self.max = (int(v) for v in m.groups())
        self.hashes = re.findall(r"(?m)^frame (\d+) hash (\w+)", text)
        self.frames = [tuple(int(v) for v in row) for row in re.findall(
            r"(?m)^  (\d+) instructions, (\d+) passes, (\d+) meshlets drawn", text)]
        if len(self.frames) != len(self.hashes) or not self.frames:
            sys.exit(f"figures: {what}: not a runtime image's output")


def runtime_figures(f, core, text, what):
    run = RuntimeRun(text, what)
    lo, mid, hi = run.min, run.median, run.max
    p = f"{core}.sequence"
    f[f"{p}.min"], f[f"{p}.median"], f[f"{p}.max"] = mega(lo), mega(mid), mega(hi)
    f[f"{p}.max_exact"] = grouped(hi)
    f[f"{p}.frames"] = str(len(run.frames))
    m = need(r"instructions per frame \(whole frame\): min (\d+) median (\d+) max (\d+)", text, what)
    f[f"{p}.frame_min"], f[f"{p}.frame_median"], f[f"{p}.frame_max"] = (
        mega(int(v)) for v in m.groups())
    m = need(r"re-bake of light 0 \((\d+) materials, (\d+) samples\): (\d+) instructions; "
             r"renderer (\d+) bytes with light spectra", text, what)
    f[f"{core}.rebake"] = grouped(int(m.group(3)))
    f[f"{core}.rebake.share"] = f"{100 * int(m.group(3)) / mid:.1f}%"
    m = need(r"RAM: data\+bss (\d+) .*renderer strips (\d+) \(whole frame (\d+) with its "
             r"framebuffer\), stack high water (\d+) \(bound (\d+)\): strips (\d+) bytes, whole "
             r"frame (\d+) bytes", text, what)
    keys = ["data_bss", "renderer_strips", "renderer_frame", "stack", "stack_bound", "strips",
            "frame"]
    for k, v in zip(keys, m.groups()):
        f[f"{core}.ram.{k}"] = grouped(int(v))
    f[f"{core}.pack"] = grouped(int(need(r"pack in flash: (\d+) bytes", text, what).group(1)))
    text_bytes, _, _ = sizes(text, what)
    f[f"{core}.runtime.text"] = grouped(text_bytes)
    return run


def goal_figures(f, run):
    """The M7 sequence against its goal: at most 20 M instructions a frame."""
    f["m7.sequence.within_goal"] = str(sum(1 for count, _, _ in run.frames if count <= M7_GOAL))
    f["m7.sequence.over_goal"] = f"{run.max / M7_GOAL:.2f}"
    f["m7.sequence.fps600"] = f"{600e6 / run.max:.0f}"  # frames a second at 600 MHz, one a cycle


def frame_figures(f, key, text, what):
    n = int(need(r"instructions per frame: (\d+)", text, what).group(1))
    f[key] = grouped(n)
    f[f"{key}.m"] = mega(n)
    t, d, b = sizes(text, what)
    f[f"{key}.text_bytes"], f[f"{key}.data_bytes"], f[f"{key}.bss_bytes"] = (
        grouped(t), grouped(d), grouped(b))
    m = need(r"(?m)^frame (\d+x\d+) hash (\w+) triangles (\d+) drawn (\d+)", text, what)
    f[f"{key}.hash"], f[f"{key}.drawn"] = m.group(2), grouped(int(m.group(4)))
    f[f"{key}.text"] = f"{t / 1e6:.2f} MB"
    f[f"{key}.bss"] = f"{b / 1e6:.2f} MB"
    f[f"{key}.flash"] = f"{(t + d) / 1e6:.2f} MB"
    f[f"{key}.ram"] = f"{(d + b) / 1e6:.2f} MB"
    f[f"{key}.flash_bytes"], f[f"{key}.ram_bytes"] = grouped(t + d), grouped(d + b)
    return n


def strips_ram(text, what):
    """RAM in strips (data, bss, the renderer's memory and the stack) a runtime image printed."""
    return int(need(r"stack high water \d+ \(bound \d+\): strips (\d+) bytes", text, what).group(1))


def strip_table(f, raw, sequence):
    rows = []
    for name in sorted(os.listdir(raw)):
        m = re.fullmatch(r"m7-strips-(\d+)\.txt", name)
        if not m:
            continue
        text = read(raw, name)
        run = RuntimeRun(text, name)
        ram = strips_ram(text, name)
        if run.hashes != sequence.hashes:
            sys.exit(f"figures: {name}: the frames differ from the 64-row strips' (a defect)")
        rows.append((int(m.group(1)), run.max, run.median, ram,
                     statistics.mean(p for _, p, _ in run.frames),
                     statistics.mean(s for _, _, s in run.frames)))
    rows.sort()
    by_rows = {r[0]: r for r in rows}
    if 64 in by_rows and 80 in by_rows:  # the sequence's height against the next one up
        f["m7.strips.64_vs_80"] = f"{100 * (by_rows[64][1] / by_rows[80][1] - 1):.1f}%"
        f["m7.strips.64_vs_80_kb"] = f"{(by_rows[80][3] - by_rows[64][3]) / 1000:.0f} KB"
    out = ["| strip (pixel rows) | max instructions | median | RAM (strips) | geometry passes a "
           "frame | meshlet submissions a frame |", "|---|---|---|---|---|---|"]
    for rows_px, hi, mid, ram, passes, subs in rows:
        over = " (past 256 KB)" if ram > 256 * 1024 else ""
        name = f"**{rows_px}** (the sequence's)" if rows_px == 64 else str(rows_px)
        out.append(f"| {name} | {mega(hi, 2)} | {mega(mid, 2)} | {grouped(ram)}{over} | "
                   f"{passes:.0f} | {subs:.0f} |")
    return block(out)


def carry_table(f, raw, sequence):
    """Carry slots (runtime/strip_carry.h) against instructions and RAM, strips of 64 rows: the
    default image's run and one a slot count of scripts/bench.sh's."""
    rows = []
    for name in sorted(os.listdir(raw)):
        if name != "m7-runtime.txt" and not re.fullmatch(r"m7-carry-\d+\.txt", name):
            continue
        text = read(raw, name)
        run = RuntimeRun(text, name)
        if run.hashes != sequence.hashes:
            sys.exit(f"figures: {name}: the frames differ from the default image's (a defect)")
        slots = int(need(r"(\d+) carry slots", text, name).group(1))
        rows.append((slots, run.max, run.median, strips_ram(text, name), name == "m7-runtime.txt"))
    rows.sort()
    none = rows[0]
    if none[0] != 0:
        sys.exit("figures: no run without carry slots (m7-carry-0.txt)")
    default = next(r for r in rows if r[4])
    f["m7.carry.saved"] = f"{100 * (1 - default[1] / none[1]):.1f}%"
    most = rows[-1]  # the most slots measured, against the default
    f["m7.carry.most"] = str(most[0])
    f["m7.carry.most_saved"] = f"{100 * (1 - most[1] / default[1]):.1f}%"
    f["m7.carry.most_kb"] = f"{(most[3] - default[3]) / 1000:.0f} KB"
    out = ["| carry slots | max instructions | median | RAM (strips) |", "|---|---|---|---|"]
    for slots, hi, mid, ram, is_default in rows:
        over = " (past 256 KB)" if ram > 256 * 1024 else ""
        name = f"**{slots}** (the default)" if is_default else str(slots)
        out.append(f"| {name} | {mega(hi, 2)} | {mega(mid, 2)} | {grouped(ram)}{over} |")
    return block(out)


def lobe_table(f, raw, m7, m3):
    """Lobe-free meshlets (runtime/lobe_bound.h) on against off, on both cores: the default
    images' runs and scripts/bench.sh's builds without them, which must draw the same frames."""
    out = ["| core | lobe-free meshlets | max instructions | median | lobe-free meshlets a frame |",
           "|---|---|---|---|---|"]
    for core, on in (("m7", m7), ("m3", m3)):
        name = f"{core}-lobe-off.txt"
        off = RuntimeRun(read(raw, name), name)
        if off.hashes != on.hashes:
            sys.exit(f"figures: {name}: the frames differ from the default image's (a defect)")
        text = read(raw, f"{core}-runtime.txt")
        per_frame = [int(v) for v in re.findall(r"(\d+) without their lobe", text)]
        if len(per_frame) != len(on.frames):
            sys.exit(f"figures: {core}-runtime.txt: no lobe-free count a frame")
        mean = sum(per_frame) / len(per_frame)
        label = {"m7": "Cortex-M7", "m3": "Cortex-M3"}[core]
        out.append(f"| {label} | off | {mega(off.max, 2)} | {mega(off.median, 2)} | 0 |")
        out.append(f"| {label} | **on** (the default) | {mega(on.max, 2)} | {mega(on.median, 2)} "
                   f"| {mean:.0f} |")
        f[f"{core}.lobe.saved_max"] = f"{100 * (1 - on.max / off.max):.1f}%"
        f[f"{core}.lobe.saved_median"] = f"{100 * (1 - on.median / off.median):.1f}%"
        f[f"{core}.lobe.per_frame"] = f"{mean:.0f}"
    return block(out)


def table_rows(text):
    """The rows of the first Markdown table in text, as lists of cells."""
    rows = []
    for line in text.splitlines():
        if line.startswith("|---"):
            continue
        if line.startswith("|"):
            rows.append([c.strip() for c in line.strip().strip("|").split("|")])
        elif rows:
            break
    return rows[1:]


def process_figures(f, suffix, text):
    """llvmpipe against spectrast, each in its own process: the ratio of every row."""
    table = [line for line in text.splitlines() if line.startswith("|")]
    f[f"pvp.{suffix}.table"] = block(table)
    ratios = {}
    # The goal frame and the modelled mesh by short names; --full's other meshes by their own.
    scenes = {"sphere-100k-1280x720": "sphere", "engine-121k": "engine"}
    variants = {"baked float": "baked", "baked fixed-mcu": "mcu", "sampled:16 float": "sampled16"}
    for scene, target, variant, ours, theirs, ratio, _ in table_rows(text):
        name = scene.split(" (")[0]
        s = scenes.get(name, name)
        t = "half" if target.startswith("RGBA16F") else "srgb8"
        v = variants.get(variant, re.sub(r"[^a-z0-9]+", "-", variant))
        k = f"pvp.{suffix}.{s}.{t}.{v}"
        f[k] = ratio
        f[f"{k}.ms"] = f"{ours} / {theirs} ms"
        ratios.setdefault(v, []).append(float(ratio))
    for v, values in ratios.items():  # the range over scenes and targets
        f[f"pvp.{suffix}.{v}.lo"], f[f"pvp.{suffix}.{v}.hi"] = (
            f"{min(values):.2f}", f"{max(values):.2f}")


def scaling_figures(f, text):
    fits = re.findall(r"linear fit: (-?[0-9.]+) ms \+ (-?[0-9.]+) (ns|us|ms) per (\w+)", text)
    for base, slope, unit, what in fits:
        sign = "-" if slope.startswith("-") else "+"
        f[f"scaling.{what}"] = f"{base} ms {sign} {slope.lstrip('-')} {unit} per {what}"
    m = need(r"speedup on 2 threads: ([0-9.]+)x", text, "scaling")
    f["threads.two_over_one"] = m.group(1)


def stage_figures(f, text):
    f["stage.table"] = block([line for line in text.splitlines() if line.startswith("|")])
    names = {"rasterisation": "raster", "shading": "shading", "tile clear": "clear",
             "binning": "binning", "setup": "setup", "vertex": "vertex"}
    for stage, count, share in table_rows(text):
        for prefix, key in names.items():
            if stage.startswith(prefix):
                f[f"stage.{key}"] = f"{round(float(share.rstrip('%')))}%"
        if stage.startswith("**frame"):
            f["stage.frame"] = mega(int(count.strip("*").replace(",", "")))


def demo_figures(f, demo, sim):
    m = need(r"(\d+)x(\d+), (\d+) triangles \((\d+) drawn", demo, "demo.txt")
    f["demo.size"] = f"{m.group(1)}x{m.group(2)}"
    f["demo.triangles"], f["demo.drawn"] = grouped(int(m.group(3))), grouped(int(m.group(4)))
    m = need(r"(\d+) threads?\n.*setup\+bin ([0-9.]+) ms, raster\+shade ([0-9.]+) ms", demo,
             "demo.txt")
    f["demo.threads"] = m.group(1)
    f["demo.setup_ms"], f["demo.raster_ms"] = m.group(2), m.group(3)
    m = need(r"CIEDE2000 mean ([0-9.]+), p95 ([0-9.]+), max ([0-9.]+); XYZ relative ([0-9.e+-]+) "
             r"\(\d+ pixels; \S+ frame ([0-9.]+) ms, reference ([0-9.]+) ms\)", demo, "demo.txt")
    f["demo.de_mean"] = f"{float(m.group(1)):.2f}"
    f["demo.de_p95"] = f"{float(m.group(2)):.2f}"
    f["demo.de_max"] = f"{float(m.group(3)):.2f}"
    f["demo.xyz"] = f"{float(m.group(4)):.1e}"
    f["demo.reference_ms"] = f"{float(m.group(6)):.0f}"
    m = need(r"median ([0-9.]+) ms, max [0-9.]+ ms \(render median ([0-9.]+) ms\)", sim, "sim.txt")
    f["sim.frame_ms"], f["sim.render_ms"] = f"{float(m.group(1)):.0f}", f"{float(m.group(2)):.0f}"
    f["sim.fps"] = f"{float(need(r'rate: ([0-9.]+) fps', sim, 'sim.txt').group(1)):.0f}"


# The README's rows of the accuracy report: scene, its name there.
REPORT_SCENES = [("tcs-d65", "TCS under D65"), ("tcs-f11", "TCS under F11"),
                 ("metals", "Au, Cu, Ag, Al spheres"), ("lasers", "TCS under laser lines"),
                 ("blackbody-1000", "blackbody 1000 K")]


def report_figures(f, csv_text):
    import csv
    import io
    rows = list(csv.DictReader(io.StringIO(csv_text)))
    table = ["| scene | reference | baked (max dE00) | sampled:16 mean / max dE00 | fewest bands, "
             "mean dE00 < 1 |", "|---|---|---|---|---|"]

    def row(scene, mode, numeric, bands=None):
        for r in rows:
            if (r["scene"], r["mode"], r["numeric"]) == (scene, mode, numeric) and (
                    bands is None or int(r["bands"]) == bands):
                return r
        sys.exit(f"figures: report.csv has no {scene} {mode} {numeric} {bands}")

    for scene, name in REPORT_SCENES:
        ref, baked = row(scene, "reference", "float"), row(scene, "baked", "float")
        s16 = row(scene, "sampled", "float", 16)
        fewest = min((int(r["bands"]) for r in rows if (r["scene"], r["mode"], r["numeric"]) ==
                      (scene, "sampled", "float") and float(r["mean_de2000"]) < 1.0), default=None)
        table.append(f"| {name} | {float(ref['median_ms']):.2f} ms | "
                     f"{float(baked['median_ms']):.2f} ms ({float(baked['max_de2000']):.4f}) | "
                     f"{float(s16['mean_de2000']):.2f} / {float(s16['max_de2000']):.2f} | "
                     f"{fewest if fewest is not None else 'none'} |")
    f["report.table"] = block(table)
    accuracy_table(f, rows, row)
    f["report.scenes"] = str(len({r["scene"] for r in rows}))
    worst = max(float(r["max_de2000"]) for r in rows if r["mode"] == "baked")
    f["report.baked_worst"] = f"{worst:.4f}"
    worst = max(float(r["max_de2000"]) for r in rows
                if r["mode"] == "baked" and r["numeric"] == "fixed-mcu")
    f["report.mcu_worst"] = f"{worst:.4f}"


def accuracy_table(f, rows, row):
    """docs/accuracy.md's table of every scene, and the figures its text draws from it."""
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    table = ["| scene | reference ms | baked float ms (max dE00) | fewest bands for mean dE00 < 1 | "
             "sampled:16 mean / max dE00 | baked fixed ms (max dE00) | baked fixed-mcu ms (max "
             "dE00) |", "|---|---|---|---|---|---|---|"]
    ratios = {"fixed": [], "fixed-mcu": []}
    worst = {"float": (0.0, ""), "fixed": (0.0, ""), "fixed-mcu": (0.0, "")}
    for scene in scenes:
        ref = row(scene, "reference", "float")
        baked = {n: row(scene, "baked", n) for n in ("float", "fixed", "fixed-mcu")}
        s16 = row(scene, "sampled", "float", 16)
        lit = sorted((int(r["bands"]), float(r["median_ms"])) for r in rows
                     if (r["scene"], r["mode"], r["numeric"]) == (scene, "sampled", "float")
                     and float(r["mean_de2000"]) < 1.0)
        fewest = f"{lit[0][0]} ({lit[0][1]:.2f} ms)" if lit else "none"
        cell = {n: f"{float(b['median_ms']):.2f} ({float(b['max_de2000']):.4f})"
                for n, b in baked.items()}
        table.append(f"| {scene} | {float(ref['median_ms']):.2f} | {cell['float']} | {fewest} | "
                     f"{float(s16['mean_de2000']):.3f} / {float(s16['max_de2000']):.3f} | "
                     f"{cell['fixed']} | {cell['fixed-mcu']} |")
        for n in ratios:
            ratios[n].append(float(baked[n]["median_ms"]) / float(baked["float"]["median_ms"]))
        for n, b in baked.items():
            if float(b["max_de2000"]) > worst[n][0]:
                worst[n] = (float(b["max_de2000"]), scene)
    f["accuracy.table"] = block(table)
    for n, key in (("float", "float"), ("fixed", "fixed"), ("fixed-mcu", "mcu")):
        f[f"accuracy.{key}_worst"] = f"{worst[n][0]:.4f}"
        f[f"accuracy.{key}_worst_scene"] = worst[n][1] or "none"
    for n, key in (("fixed", "fixed"), ("fixed-mcu", "mcu")):
        f[f"accuracy.{key}_over_float.lo"] = f"{min(ratios[n]):.1f}"
        f[f"accuracy.{key}_over_float.hi"] = f"{max(ratios[n]):.1f}"
    metals_ref = float(row("metals", "reference", "float")["median_ms"])
    f["accuracy.metals_speedup"] = f"{metals_ref / float(row('metals', 'baked', 'float')['median_ms']):.0f}"


def collect(raw, out_path):
    f = {}
    m7 = runtime_figures(f, "m7", read(raw, "m7-runtime.txt"), "m7-runtime.txt")
    m3 = runtime_figures(f, "m3", read(raw, "m3-runtime.txt"), "m3-runtime.txt")
    fixed = runtime_figures(f, "m7fixed", read(raw, "m7-runtime-fixed.txt"), "m7-runtime-fixed.txt")
    goal_figures(f, m7)
    f["m3_over_m7"] = f"{m3.max / m7.max:.2f}"
    f["vertex_stages.same_frames"] = str(len(set(m7.hashes) & set(fixed.hashes)))
    budget = frame_figures(f, "m7.budget", read(raw, "m7-budget.txt"), "m7-budget.txt")
    f["m7.budget.margin"] = f"{100 * abs(M7_GOAL - budget) / M7_GOAL:.1f}%"
    f["m7.budget.under"] = "under" if budget <= M7_GOAL else "over"
    frame_figures(f, "m3.budget", read(raw, "m3-budget.txt"), "m3-budget.txt")
    symbols = read(raw, "m7-budget-symbols.txt")
    for name, key in (("g_workspace", "workspace"), ("g_arena", "arena"),
                      ("g_framebuffer", "framebuffer")):
        m = need(rf"(?m)^[0-9a-f]+ ([0-9a-f]+) \w .*\b{name}$", symbols, "m7-budget-symbols.txt")
        f[f"m7.budget.{key}"] = grouped(int(m.group(1), 16))
    frame_figures(f, "m7.boards", read(raw, "m7-boards.txt"), "m7-boards.txt")
    frame_figures(f, "m3.boards", read(raw, "m3-boards.txt"), "m3-boards.txt")
    f["m7.strip_table"] = strip_table(f, raw, m7)
    f["m7.carry_table"] = carry_table(f, raw, m7)
    f["m7.lobe_table"] = lobe_table(f, raw, m7, m3)
    process_figures(f, "one", read(raw, "pvp-one.md"))
    process_figures(f, "all", read(raw, "pvp-all.md"))
    scaling_figures(f, read(raw, "scaling.md"))
    stage_figures(f, read(raw, "stage.md"))
    demo_figures(f, read(raw, "demo.txt"), read(raw, "sim.txt"))
    report_figures(f, read(raw, os.path.join("report", "report.csv")))
    m = need(r"(\d+) of (\d+) cases hold", read(raw, "stability.txt"), "stability.txt")
    f["stability.cases"], f["stability.holding"] = m.group(2), m.group(1)
    run = json.loads(read(raw, "run.json"))
    write_atomically(out_path, json.dumps({"run": run, "figures": f}, indent=1, sort_keys=True)
                     + "\n")


def block(lines):
    """A table as a block span's value: blank lines around it, so Markdown sees the comments and
    the table as separate blocks."""
    return "\n\n" + "\n".join(lines) + "\n\n"


def write_atomically(path, text):
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as out:
        out.write(text)
    os.replace(tmp, path)


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def spans(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return text, [(m, text.count("\n", 0, m.start()) + 1) for m in SPAN.finditer(text)]


def write(figures_path):
    record = load(figures_path)
    figures = record["figures"]
    missing = []
    for path in documents():
        text, found = spans(path)
        for m, line in found:
            if m.group(1) not in figures:
                missing.append(f"{os.path.relpath(path, ROOT)}:{line}: no figure {m.group(1)!r}")
    if missing:
        sys.exit("figures: " + "\n".join(missing))
    for path in documents():
        text, found = spans(path)
        if not found:
            continue
        new = SPAN.sub(lambda m: f"<!--f:{m.group(1)}-->{figures[m.group(1)]}<!--/f-->", text)
        if new != text:
            write_atomically(path, new)
    if os.path.abspath(figures_path) != record_path():
        write_atomically(record_path(), json.dumps(record, indent=1, sort_keys=True) + "\n")


def check():
    figures = load(record_path())["figures"]
    problems, used = [], 0
    for path in documents():
        _, found = spans(path)
        for m, line in found:
            used += 1
            where = f"{os.path.relpath(path, ROOT)}:{line}"
            key, value = m.group(1), m.group(2)
            if key not in figures:
                problems.append(f"{where}: figure {key!r} is not in docs/figures.json")
            elif value != figures[key]:
                problems.append(f"{where}: figure {key!r} reads {value!r} here, "
                                f"{figures[key]!r} in docs/figures.json")
    if problems:
        print("\n".join(problems), file=sys.stderr)
        print("figures: the docs disagree with the recorded run: run scripts/bench.sh "
              "(or bench/figures.py write docs/figures.json)", file=sys.stderr)
        sys.exit(1)
    print(f"figures: {used} quoted figures agree with docs/figures.json")


def main():
    global ROOT
    args = sys.argv[1:]
    if len(args) >= 2 and args[0] == "--root":
        ROOT, args = os.path.abspath(args[1]), args[2:]
    if len(args) == 3 and args[0] == "collect":
        collect(args[1], args[2])
    elif len(args) == 2 and args[0] == "write":
        write(args[1])
    elif args == ["check"]:
        check()
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
