#!/usr/bin/env python3
"""The plot of an `occam score` folder: per suite scene, coverage against ns per ray (log) of
every camera's points, the points on the scene's Pareto front ringed. Reads <out>/score.json,
writes <out>/score_fronts.png.

Usage: plot_score.py results/score
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(os.path.join(out, "score.json")) as f:
        score = json.load(f)
    scenes = [s["name"] for s in score["scenes"]]
    cameras = score["cameras"]
    columns = 3
    rows = max(1, math.ceil(len(scenes) / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.2 * rows), squeeze=False)
    markers = "osD^vP*X"
    for k, scene in enumerate(scenes):
        ax = axes[k // columns][k % columns]
        for c, camera in enumerate(cameras):
            pts = [p for p in score["points"]
                   if p["scene"] == scene and p["camera"] == camera and p["coverage"] is not None]
            if not pts:
                continue
            ax.scatter([p["ns_per_ray"] for p in pts], [100 * p["coverage"] for p in pts],
                       marker=markers[c % len(markers)], label=camera, s=22)
            front = [p for p in pts if p["on_front"]]
            ax.scatter([p["ns_per_ray"] for p in front], [100 * p["coverage"] for p in front],
                       s=110, facecolors="none", edgecolors="black", linewidths=0.8)
        ax.set_xscale("log")
        ax.set_title(scene, fontsize=10)
        ax.set_xlabel("ns per ray")
        ax.set_ylabel("coverage (%)")
        ax.grid(alpha=0.3)
    for k in range(len(scenes), rows * columns):
        axes[k // columns][k % columns].axis("off")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.965), ncol=len(cameras))
    fig.suptitle(f"occam score {score['camera']} (suite {score['suite_version']}); ringed: on the front",
                 y=0.995, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(os.path.join(out, "score_fronts.png"), dpi=90)
    plt.close(fig)
    print(f"plot_score: wrote {os.path.join(out, 'score_fronts.png')}")


if __name__ == "__main__":
    main(sys.argv[1])
