#!/usr/bin/env python3
"""The README's score tables from an `occam score` folder: the ranking, then one row per suite
scene with each camera's best coverage (over its methods and impostor resolutions; the method
and resolution named) and that point's ns per ray; * where the camera is on the scene's front.

Usage: score_table.py results/reference/score/score.json
"""
import json
import sys


def main(path):
    with open(path) as f:
        score = json.load(f)
    cameras = score["cameras"]
    print(f"Suite {score['suite_version']}, code `{score['code_version']}`"
          f"{', timed' if score['timed'] else ', untimed'}.\n")
    print("| rank | camera | scenes on the front | area under coverage-vs-time |")
    print("| --- | --- | --- | --- |")
    for r in score["ranking"]:
        print(f"| {r['rank']} | {r['camera']} | {r['fronts']} of {len(score['scenes'])} | {r['area']:.4f} |")
    print()
    print("| scene | " + " | ".join(cameras) + " |")
    print("| --- |" + " --- |" * len(cameras))
    for scene in (s["name"] for s in score["scenes"]):
        cells = []
        for camera in cameras:
            pts = [p for p in score["points"]
                   if p["scene"] == scene and p["camera"] == camera and p["coverage"] is not None]
            if not pts:
                cells.append("-")
                continue
            best = max(pts, key=lambda p: (p["coverage"], -p["ns_per_ray"]))
            front = any(p["on_front"] for p in pts)
            cells.append(f"{100 * best['coverage']:.1f}% ({best['method']} {best['resolution']}, "
                         f"{best['ns_per_ray']:.0f} ns){' *' if front else ''}")
        print(f"| {scene} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
