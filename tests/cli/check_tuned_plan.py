#!/usr/bin/env python3
"""experiments/tuned.toml gives every camera the same budget: on each scene, as many settings of
the pinhole (its distance and field of view) as of the SPOC and of the graph camera, more than one.

    check_tuned_plan.py OCCAM experiments/tuned.toml

Reads the points `occam run --dry-run` lists.
"""
import collections
import re
import subprocess
import sys


def main(occam, descriptor):
    out = subprocess.run([occam, "run", descriptor, "--dry-run"], check=True, capture_output=True,
                         text=True).stdout
    settings = collections.defaultdict(set)  # (scene, camera) -> the camera's own keys per point
    for line in out.splitlines():
        m = re.match(r"\s+[0-9a-f]{16} (\w+) \w+ (.*)$", line)
        if not m:
            continue
        camera, keys = m.group(1), m.group(2)
        scene = re.search(r'scene\.object="([^"]+)"', keys).group(1)
        own = tuple(sorted(re.findall(rf'{camera}\.\w+=(?:"[^"]*"|\S+)', keys)))
        settings[(scene, camera)].add(own)
    scenes = sorted({scene for scene, _ in settings})
    if not scenes:
        sys.exit(f"no points in the plan:\n{out}")
    for scene in scenes:
        counts = {c: len(settings[(scene, c)]) for c in ("pinhole", "spoc", "graph")}
        print(scene, counts, sorted(settings[(scene, "pinhole")]))
        if counts["pinhole"] < 2 or len(set(counts.values())) != 1:
            sys.exit(f"{scene}: settings per camera {counts}; expected the same number, over one")
        if not any(any("distance_scale" in k for k in s) for s in settings[(scene, "pinhole")]) or \
           not any(any("fov_margin" in k for k in s) for s in settings[(scene, "pinhole")]):
            sys.exit(f"{scene}: the pinhole's distance and field of view are not both swept")


if __name__ == "__main__":
    main(*sys.argv[1:3])
