#!/usr/bin/env python3
"""Plots a spectrast accuracy report: for every scene, mean CIEDE2000 against median frame time on
log-log axes, one series per number format, the Pareto front marked, and the target lines of
report.md's "what to pick" table.  Usage: plot_report.py DIR  (reads DIR/report.csv, writes
DIR/SCENE.png and DIR/overview.png)."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(directory):
    rows = list(csv.DictReader(open(os.path.join(directory, "report.csv"))))
    scenes = []
    for r in rows:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])
    overview, axes = plt.subplots(1, 1, figsize=(7, 5))
    for scene in scenes:
        mine = [r for r in rows if r["scene"] == scene and r["mode"] != "reference"]
        ref = [r for r in rows if r["scene"] == scene and r["mode"] == "reference"]
        fig, ax = plt.subplots(figsize=(7, 5))
        for numeric, marker in (("float", "o"), ("fixed", "s")):
            pts = [r for r in mine if r["numeric"] == numeric]
            if not pts:
                continue
            xs = [float(r["median_ms"]) for r in pts]
            ys = [max(float(r["mean_de2000"]), 1e-5) for r in pts]
            ax.scatter(xs, ys, marker=marker, label=numeric, alpha=0.8)
            for r, x, y in zip(pts, xs, ys):
                label = "baked" if r["mode"] == "baked" else r["bands"]
                ax.annotate(label, (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
        front = sorted((float(r["median_ms"]), max(float(r["mean_de2000"]), 1e-5)) for r in mine if r["pareto"] == "1")
        if front:
            ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1)
            ax.scatter([p[0] for p in front], [p[1] for p in front], s=160, facecolors="none",
                       edgecolors="k", label="Pareto front")
            axes.plot([p[0] for p in front], [p[1] for p in front], "-o", ms=3, label=scene)
        if ref:
            ax.axvline(float(ref[0]["median_ms"]), color="grey", lw=1, ls=":", label="reference time")
        for target in (2.0, 1.0, 0.5, 0.1):
            ax.axhline(target, color="red", lw=0.5, alpha=0.4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("median frame time (ms)")
        ax.set_ylabel("mean CIEDE2000 against reference")
        ax.set_title(scene)
        ax.legend(fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(directory, scene + ".png"), dpi=110)
        plt.close(fig)
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("median frame time (ms)")
    axes.set_ylabel("mean CIEDE2000 against reference")
    axes.set_title("Pareto fronts of every scene")
    axes.legend(fontsize=7)
    axes.grid(True, which="both", alpha=0.3)
    overview.tight_layout()
    overview.savefig(os.path.join(directory, "overview.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
