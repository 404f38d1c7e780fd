#!/usr/bin/env python3
"""spectrast against llvmpipe as a user choosing between them would run them: each renderer in its
own process, drawing one scene file's frames back to back after its warm-up, the processes taking
turns (peer, then each spectrast variant, round after round) so that a change in the machine's
load falls on all of them alike.

  bench/process_vs_process.py BUILD [--set goal|full|quick] [--rounds R] [--frames F]
                              [--threads one|all] [--target half|srgb8|both]

  llvmpipe: BUILD/bench/llvmpipe_frames SCENE --frames F --target T --threads one|all
  spectrast: BUILD/apps/spectrast render SCENE --repeat F --threads 1|0 --quiet, with
             --repeat-srgb8 for the sRGB8 target (its frame is linear; a display needs the encode)

Each process prints its frame median; a row gives the median over the rounds of each renderer's
medians, and llvmpipe / spectrast (> 1: spectrast is faster). Prints Markdown.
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
           "srgb8": "SRGB8_ALPHA8 / frame encoded to sRGB8"}
MEDIAN = re.compile(r"frame median: ([0-9.]+) ms")


def frame_median(command, env=None):
    run = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    if run.returncode != 0:
        sys.exit(f"process_vs_process: {' '.join(command)} failed:\n{run.stderr}")
    found = MEDIAN.search(run.stdout)
    if not found:
        sys.exit(f"process_vs_process: no frame median from {' '.join(command)}:\n{run.stdout}")
    return float(found.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("build")
    parser.add_argument("--set", default="goal", choices=["goal", "full", "quick"])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--threads", default="one", choices=["one", "all"])
    parser.add_argument("--target", default="both", choices=["half", "srgb8", "both"])
    a = parser.parse_args()
    peer = os.path.join(a.build, "bench", "llvmpipe_frames")
    ours = os.path.join(a.build, "apps", "spectrast")
    targets = ["half", "srgb8"] if a.target == "both" else [a.target]
    with tempfile.TemporaryDirectory() as scenes:
        listed = subprocess.run([os.path.join(a.build, "bench", "vs_llvmpipe"), "--write-scenes",
                                 scenes, "--set", a.set], capture_output=True, text=True,
                                check=True).stdout.split()
        exr = os.path.join(scenes, "frame.exr")
        print(f"each renderer in its own process; median over {a.rounds} rounds of each "
              f"process's median of {a.frames} frames after warm-up; llvmpipe "
              f"{'LP_NUM_THREADS=0' if a.threads == 'one' else 'with its default threads'}, "
              f"spectrast --threads {1 if a.threads == 'one' else 0}\n")
        print("| scene | target (llvmpipe / spectrast) | spectrast | spectrast ms | llvmpipe ms "
              "| llvmpipe / spectrast |\n|---|---|---|---|---|---|")
        for scene in listed:
            with open(scene, encoding="utf-8") as f:
                image = json.load(f)["image"]
            name = os.path.basename(scene)[:-len(".json")]
            for target in targets:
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
                for variant, _ in VARIANTS:
                    ms = statistics.median(mine[variant])
                    print(f"| {name} ({image['width']}x{image['height']}) | {TARGETS[target]} "
                          f"| {variant} | {ms:.2f} | {peer_ms:.2f} | {peer_ms / ms:.2f} |",
                          flush=True)


if __name__ == "__main__":
    main()
