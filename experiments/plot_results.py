#!/usr/bin/env python3
"""Plots for an occam experiment report: error against run time with the Pareto front marked,
and one plot per swept parameter. Reads <results>/results.jsonl, writes PNGs beside it.

Usage: plot_results.py results/<experiment>
"""
import json
from math import nan
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def label(row):
    return f"{row.get('param.impostor.camera', '?')}/{row.get('param.intersect.method', '?')}"


def pareto(points):
    """Indices of points no other point beats on both time and error (lower is better)."""
    front = []
    for i, (t, e) in enumerate(points):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for j, (t2, e2) in enumerate(points) if j != i):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def main(folder):
    rows = [json.loads(line) for line in open(os.path.join(folder, "results.jsonl")) if line.strip()]
    # Points with no ground-truth hits have no coverage (null): nothing to plot for them.
    rows = [r for r in rows if r.get("status") == "ok" and r.get("metrics.coverage") is not None]
    if not rows:
        print("plot_results: no finished points with ground truth; no plots")
        return
    written = []
    # Error against run time, two errors: the reflection image's RMSE against the ground-truth
    # image (what a viewer sees), and the position error of the hits (what a renderer relies on).
    xs = [max(r.get("metrics.ns_per_ray", 0.0), 1e-3) for r in rows]
    errors = [("image RMSE vs ground truth", [r.get("metrics.image_rmse", 0.0) for r in rows], "linear"),
              ("mean position error (bounding radii)", [max(r.get("metrics.position_error_mean", 0.0), 1e-7) for r in rows], "log")]
    groups = sorted({label(r) for r in rows})
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, (title, ys, scale) in zip(axes, errors):
        for g in groups:
            idx = [i for i, r in enumerate(rows) if label(r) == g]
            ax.scatter([xs[i] for i in idx], [ys[i] for i in idx], label=g, s=28)
        front = pareto(list(zip(xs, ys)))
        ax.plot([xs[i] for i in front], [ys[i] for i in front], "k--", lw=1, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale(scale)
        ax.set_xlabel("intersection time per ray (ns)")
        ax.set_ylabel(title)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("error against run time")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "error_vs_time.png"), dpi=110)
    plt.close(fig)
    written.append("error_vs_time.png")
    # One plot per parameter that varies across the points.
    keys = {k for r in rows for k in r if k.startswith("param.")}
    params = [k for k in keys
              if len({json.dumps(r[k]) for r in rows if k in r}) > 1
              and all(isinstance(r[k], (int, float)) and not isinstance(r[k], bool) for r in rows if k in r)]
    for key in sorted(params):
        fig, ax = plt.subplots(figsize=(6, 4))
        for g in groups:
            band = lambda r: nan if r.get("metrics.band_coverage") is None else r["metrics.band_coverage"]
            pts = sorted((r[key], r["metrics.coverage"], band(r)) for r in rows
                         if label(r) == g and key in r)
            if not pts:
                continue
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"{g} coverage")
            ax.plot([p[0] for p in pts], [p[2] for p in pts], "x:", label=f"{g} band")
        ax.set_xlabel(key[len("param."):])
        ax.set_ylabel("coverage")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        name = "axis_" + key[len("param."):].replace(".", "_") + ".png"
        fig.savefig(os.path.join(folder, name), dpi=110)
        plt.close(fig)
        written.append(name)
    print("plot_results: wrote " + ", ".join(written))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
