#!/usr/bin/env python3
"""The best setting of each camera per scene in a results folder, beside the others.

    experiments/best_setting.py results/tuned

Best is the highest coverage (a hit within the tolerance of the truth, on its object), then band
coverage. The setting is what tuned.toml sweeps: the pinhole's distance_scale and fov_margin, the
SPOC's pole and ramp, the graph camera's bend.
Prints a Markdown table; n/a where a share has no denominator.
"""
import csv
import os
import re
import sys


def share(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else None


def pct(v):
    return "n/a" if v is None else f"{100 * v:.1f}%"


def setting(row):
    camera = row["param.impostor.camera"]
    if camera == "pinhole":
        # A results table without the placement keys holds the pinhole at its placement.
        scale = row.get("param.pinhole.distance_scale") or "1"
        margin = row.get("param.pinhole.fov_margin") or "1.05"
        return f"distance {scale}x, fov margin {margin}"
    if camera == "spoc":
        return (f"pole {row.get('param.spoc.pole', '')}, ramp "
                f"{row.get('param.spoc.ramp_start', '')}..{row.get('param.spoc.ramp_end', '')}")
    if camera == "graph":
        ops = row.get("param.graph.ops", "")
        m = re.search(r"point=\[([^\]]*)\].*eye=\[([^\]]*)\]", ops)
        return f"bend at z = {m.group(1).split(',')[-1].strip()}, eye [{m.group(2)}]" if m else ops or "no operations"
    return "-"


def main(folder):
    rows = [r for r in csv.DictReader(open(os.path.join(folder, "results.csv"))) if r["status"] == "ok"]
    best = {}
    for r in rows:
        key = (r["param.scene.object"], r["param.impostor.camera"])
        score = (share(r, "metrics.coverage") or 0.0, share(r, "metrics.band_coverage") or 0.0)
        if key not in best or score > best[key][0]:
            best[key] = (score, r)
    print("| scene | camera | best setting | coverage | band | hidden | PSNR dB | ns/ray |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (scene, camera), (_, r) in sorted(best.items()):
        psnr = r.get("metrics.image_psnr_db", "")
        print(f"| {scene.split(':')[-1]} | {camera} | {setting(r)} | {pct(share(r, 'metrics.coverage'))} | "
              f"{pct(share(r, 'metrics.band_coverage'))} | {pct(share(r, 'metrics.hidden_coverage'))} | "
              f"{float(psnr):.1f} | {float(r.get('metrics.ns_per_ray', 0)):.0f} |" if psnr else
              f"| {scene} | {camera} | {setting(r)} | n/a | n/a | n/a | n/a | - |")


if __name__ == "__main__":
    main(sys.argv[1])
