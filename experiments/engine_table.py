#!/usr/bin/env python3
"""What engines ship against the depth impostors, scene by scene, in a results folder.

    experiments/engine_table.py results/engine_baselines

For each scene, each method family (ssr, parallax_cube, distance_impostor, envmap, and the
pinhole, SPOC and graph impostors searched by hierarchical) at its best setting (the highest
coverage, then band coverage; best_setting.py's rule), then which family wins each scene on
coverage, band coverage, hidden coverage and time. Time is the search's marginal cost per ray plus
its capture spread over the frame's rays; its winner is the fastest family that covers at least
90% of what the best covers. Prints Markdown.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from best_setting import pct, setting, share  # noqa: E402

BASELINES = ("ssr", "parallax_cube", "distance_impostor", "envmap")


def family(row):
    method = row["param.intersect.method"]
    return method if method in BASELINES else f"{row['param.impostor.camera']} impostor"


def knobs(row):
    method = row["param.intersect.method"]
    if method == "ssr":
        return f"thickness {row.get('param.intersect.thickness') or '0.05'}"
    if method == "parallax_cube":
        return f"proxy {row.get('param.intersect.proxy') or 'sphere'}"
    if method == "distance_impostor":
        return f"{row.get('param.intersect.iterations') or '8'} iterations"
    return "-" if method == "envmap" else setting(row)


def ns_per_ray(row):
    return float(row.get("metrics.ns_per_ray") or 0) + float(row.get("capture.capture_ns_per_ray") or 0)


def best_rows(rows):
    best = {}
    for r in rows:
        key = (r["param.scene.object"].split(":")[-1].split("/")[-1], family(r))
        score = (share(r, "metrics.coverage") or 0.0, share(r, "metrics.band_coverage") or 0.0)
        if key not in best or score > best[key][0]:
            best[key] = (score, r)
    return {k: r for k, (_, r) in best.items()}


def winners(scene, best):
    of_scene = {f: r for (s, f), r in best.items() if s == scene}
    def top(column):
        return max(of_scene, key=lambda f: share(of_scene[f], column) or 0.0)
    most = share(of_scene[top("metrics.coverage")], "metrics.coverage") or 0.0
    covering = [f for f, r in of_scene.items() if (share(r, "metrics.coverage") or 0.0) >= 0.9 * most]
    fastest = min(covering, key=lambda f: ns_per_ray(of_scene[f]))
    return top("metrics.coverage"), top("metrics.band_coverage"), top("metrics.hidden_coverage"), fastest


def main(folder):
    rows = [r for r in csv.DictReader(open(os.path.join(folder, "results.csv"))) if r["status"] == "ok"]
    best = best_rows(rows)
    print("| scene | method | best setting | coverage | band | hidden | ns/ray (search + capture) |"
          " speedup vs Embree |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (scene, fam), r in sorted(best.items()):
        speedup = r.get("metrics.speedup_vs_exact") or ""
        speedup = f"{float(speedup):.2f}x" if speedup else "n/a"
        print(f"| {scene} | {fam} | {knobs(r)} | {pct(share(r, 'metrics.coverage'))} | "
              f"{pct(share(r, 'metrics.band_coverage'))} | {pct(share(r, 'metrics.hidden_coverage'))} | "
              f"{float(r.get('metrics.ns_per_ray') or 0):.0f} + "
              f"{float(r.get('capture.capture_ns_per_ray') or 0):.0f} | {speedup} |")
    print()
    print("| scene | coverage | band | hidden | time (of those within 90% of the best coverage) |")
    print("| --- | --- | --- | --- | --- |")
    for scene in sorted({s for s, _ in best}):
        print("| " + " | ".join([scene, *winners(scene, best)]) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
