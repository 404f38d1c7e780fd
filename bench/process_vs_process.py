#!/usr/bin/env python3
"""spectrast against llvmpipe as a user choosing between them would run them: each renderer in its
own process, drawing one scene file's frames back to back after its warm-up, the processes taking
turns (peer, then each spectrast variant, round after round) so that a change in the machine's
load falls on all of them alike.

  bench/process_vs_process.py BUILD [--set goal|full|quick] [--scene FILE]... [--rounds R]
                              [--frames F] [--threads one|all] [--target half|srgb8|both]

  llvmpipe: BUILD/bench/llvmpipe_frames SCENE --frames F --target T --threads one|all
  spectrast: BUILD/apps/spectrast render SCENE --repeat F --threads 1|0 --quiet, with
             --repeat-srgb8 for the sRGB8 target (its frame is linear; a display needs the encode)

--set names generated meshes (bench/peer_scene.h); --scene adds scene files of one object (a
modelled mesh: scenes/bench/engine-121k.json). Each process prints its frame median; a row gives
the median over the rounds of each renderer's medians, and llvmpipe / spectrast (> 1: spectrast
is faster). Equal work is checked once a scene and target: both renderers' last frames as 8-bit
sRGB PNGs, and the share of pixels whose codes differ by more than one (oiiotool --diff).
Prints Markdown.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

VARIANTS = [  # (name, spectrast render options)
    ("baked float", ["--spectral", "baked", "--numeric", "float"]),
    ("baked fixed-mcu", ["--spectral", "baked", "--numeric", "fixed-mcu"]),
    ("sampled:16 float", ["--spectral", "sampled:16", "--numeric", "float"]),
]
TARGETS = {"half": "RGBA16F linear / linear float frame",
           "srgb8": "SRGB8_ALPHA8 / 8-bit sRGB frame"}
MEDIAN = re.compile(r"frame median: ([0-9.]+) ms")
OVER = re.compile(r"\(([0-9.]+)%\) over")


def frame_median(command, env=None):
    run = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    if run.returncode != 0:
        sys.exit(f"process_vs_process: {' '.join(command)} failed:\n{run.stderr}")
    found = MEDIAN.search(run.stdout)
    if not found:
        sys.exit(f"process_vs_process: no frame median from {' '.join(command)}:\n{run.stdout}")
    return float(found.group(1))


def differing_share(a, b):
    """Percent of pixels of two 8-bit images more than one code apart (oiiotool --diff)."""
    run = subprocess.run(["oiiotool", a, b, "--fail", "0.0040", "--diff"], capture_output=True,
                         text=True, check=False)
    found = OVER.search(run.stdout)
    return float(found.group(1)) if found else 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("build")
    parser.add_argument("--set", default="goal", choices=["goal", "full", "quick"])
    parser.add_argument("--scene", action="append", default=[])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--threads", default="one", choices=["one", "all"])
    parser.add_argument("--target", default="both", choices=["half", "srgb8", "both"])
    a = parser.parse_args()
    peer = os.path.join(a.build, "bench", "llvmpipe_frames")
    ours = os.path.join(a.build, "apps", "spectrast")
    targets = ["half", "srgb8"] if a.target == "both" else [a.target]
    with tempfile.TemporaryDirectory() as scenes:
        listed = subprocess.run([os.path.join(a.build, "bench", "vs_llvmpipe"), "--write-scenes",
                                 scenes, "--set", a.set], capture_output=True, text=True,
                                check=True).stdout.split() + a.scene
        exr = os.path.join(scenes, "frame.exr")
        print(f"each renderer in its own process; median over {a.rounds} rounds of each "
              f"process's median of {a.frames} frames after warm-up; llvmpipe "
              f"{'LP_NUM_THREADS=0' if a.threads == 'one' else 'with its default threads'}, "
              f"spectrast --threads {1 if a.threads == 'one' else 0}\n")
        print("| scene | target (llvmpipe / spectrast) | spectrast | spectrast ms | llvmpipe ms "
              "| llvmpipe / spectrast | pixels > 1 code apart |\n|---|---|---|---|---|---|---|")
        goals = []
        for scene in listed:
            with open(scene, encoding="utf-8") as f:
                image = json.load(f)["image"]
            name = os.path.basename(scene)[:-len(".json")]
            for target in targets:
                theirs_png, ours_png = (os.path.join(scenes, f"{who}.png")
                                        for who in ("llvmpipe", "spectrast"))
                subprocess.run([peer, scene, "--frames", "1", "--target", target, "--threads",
                                a.threads, "--png", theirs_png], capture_output=True, check=True)
                subprocess.run([ours, "render", scene, "-o", exr, "--png", ours_png, "--quiet"]
                               + VARIANTS[0][1], check=True)
                differ = differing_share(theirs_png, ours_png)
                theirs, mine = [], {v: [] for v, _ in VARIANTS}
                for _ in range(a.rounds):
                    theirs.append(frame_median([peer, scene, "--frames", str(a.frames),
                                                "--target", target, "--threads", a.threads]))
                    for variant, options in VARIANTS:
                        command = [ours, "render", scene, "-o", exr, "--repeat", str(a.frames),
                                   "--threads", "1" if a.threads == "one" else "0", "--quiet"]
                        if target == "srgb8":
                            command.append("--repeat-srgb8")
                        mine[variant].append(frame_median(command + options))
                peer_ms = statistics.median(theirs)
                ms_of = {v: statistics.median(mine[v]) for v, _ in VARIANTS}
                goals.append((name, target, peer_ms, ms_of))
                for variant, _ in VARIANTS:
                    ms = ms_of[variant]
                    print(f"| {name} ({image['width']}x{image['height']}) | {TARGETS[target]} "
                          f"| {variant} | {ms:.2f} | {peer_ms:.2f} | {peer_ms / ms:.2f} "
                          f"| {differ:.2f}% (baked float) |",
                          flush=True)

        print()
        baked_goal = 2.5 if a.threads == "one" else 2.0
        for name, target, peer_ms, ms_of in goals:
            where = f"{name}, {target}"
            ratio = peer_ms / ms_of["baked float"]
            print(f"goal: baked float {ratio:.2f}x llvmpipe on {where} (goal >= {baked_goal}x): "
                  f"{'met' if ratio >= baked_goal else 'NOT met'}")
            if a.threads == "one":
                ratio = peer_ms / ms_of["baked fixed-mcu"]
                print(f"goal: baked fixed-mcu {ratio:.2f}x llvmpipe on {where} (goal >= 1.5x): "
                      f"{'met' if ratio >= 1.5 else 'NOT met'}")
            cost = ms_of["sampled:16 float"] / ms_of["baked float"]
            print(f"goal: sampled:16 costs {cost:.2f}x baked on {where} (goal <= 1.5x): "
                  f"{'met' if cost <= 1.5 else 'NOT met'}")


if __name__ == "__main__":
    main()
