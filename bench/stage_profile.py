#!/usr/bin/env python3
"""Where a frame's instructions go, by stage, from a callgrind profile of spectrast render.

    bench/stage_profile.py BUILD_DIR SCENE [spectrast render options...]

Runs one frame of `spectrast render` under valgrind's callgrind, collecting only inside
Renderer::render (so scene loading, the frame plan and writing the EXR are left out), and sums
each function's own instructions into the renderer's stages. Inlined code counts where the
compiler put it: what the tile loop inlines (clearing, queueing, resolving) counts as clear and
resolve, and attribute interpolation (TileJob::pixel, Shader::shade_block) as rasterisation. Prints a Markdown table. Instruction counts, unlike times, do not depend
on what else the machine is doing."""
import os
import re
import subprocess
import sys
import tempfile

STAGES = [
    ("rasterisation (coverage, depth, interpolation)",
     r"TileJob<.*>::(traverse|pixel|partial_block|single_sample_\w+|queue)|BlockLanes|"
     r"fragment_at|fragment_from_edges|Shader::shade_block"),
    ("shading (kernels, cos^n)",
     r"shade_baked|shade_sampled|shade_spectral|shade_reference|FramePlan::shade|FixedPlan::|"
     r"spectral::fixed::|spectral::block::|__expf|__logf|__exp|__log|e_expf|e_logf|pow"),
    ("tile clear and resolve",
     r"_Function_handler|render_tile|::resolve|resolve_tile|store_clear|TileJob\(|memset|"
     r"Target::store"),
    ("binning", r"Rasterizer::bin|BinPool"),
    ("setup (clip, snap, edge functions)",
     r"Rasterizer::(submit|add|snap|outcode|plane_bits|clip_and_add|count)|setup_triangle|"
     r"clip_triangle"),
]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    build, scene, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
             "--toggle-collect=spectrast::scene::Renderer::render*",
             os.path.join(build, "apps", "spectrast"), "render", scene,
             "-o", os.path.join(tmp, "frame.exr"), "--threads", "1", "--quiet", *extra],
            check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=900)
        text = subprocess.run(["callgrind_annotate", "--threshold=100", out], check=True,
                              capture_output=True, text=True).stdout
    totals = {name: 0 for name, _ in STAGES}
    other = 0
    total = None
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?(.*)", line)
        if not m:
            continue
        count, what = int(m.group(1).replace(",", "")), m.group(2)
        if "PROGRAM TOTALS" in what:
            total = count
            continue
        if ":" not in what:
            continue
        for name, pattern in STAGES:
            if re.search(pattern, what):
                totals[name] += count
                break
        else:
            other += count
    if not total:
        sys.exit("stage_profile: no totals in the callgrind output")
    print(f"| stage | instructions | share |\n|---|---|---|")
    for name, _ in STAGES:
        print(f"| {name} | {totals[name]:,} | {100 * totals[name] / total:.1f}% |")
    print(f"| vertex transform and other | {other:,} | {100 * other / total:.1f}% |")
    print(f"| **frame** | **{total:,}** | 100% |")


if __name__ == "__main__":
    main()
