#!/usr/bin/env python3
"""experiments/plot_results.py draws one Pareto front per scene: on a results folder of two
scenes, fronts.json must hold one front per scene for each error, each the front of that scene's
points alone (no point of another scene on it), and every point of the folder must carry the
exact trace's time and its speedup against it.

Usage: check_fronts.py plot_results.py results/<name>"""
import json
import os
import subprocess
import sys

plot, folder = sys.argv[1], sys.argv[2]
run = subprocess.run(["/usr/bin/python3", plot, folder], capture_output=True, text=True)
assert run.returncode == 0, run.stdout + run.stderr
rows = [json.loads(line) for line in open(os.path.join(folder, "results.jsonl")) if line.strip()]
rows = [r for r in rows if r.get("status") == "ok"]
fronts = json.load(open(os.path.join(folder, "fronts.json")))
object_of = {r["point"]: r["param.scene.object"] for r in rows}
assert len(set(object_of.values())) == 2, object_of
assert len(fronts) == 2, fronts


def pareto(points):
    """Ids of the points no other beats on both time and error."""
    return sorted(p for p, t, e in points
                  if not any(t2 <= t and e2 <= e and (t2 < t or e2 < e) for q, t2, e2 in points if q != p))


for scene, by_error in fronts.items():
    for error, front in by_error.items():
        objects = {object_of[p] for p in front}
        assert len(objects) == 1, f"{scene} {error}: a front across scenes: {objects}"
        obj = objects.pop()
        floor = 1e-7 if error == "metrics.position_error_mean" else 0.0
        members = [(r["point"], max(r["metrics.ns_per_ray"], 1e-3), max(r.get(error) or 0.0, floor))
                   for r in rows if r["param.scene.object"] == obj]
        assert sorted(front) == pareto(members), (scene, error, front, pareto(members))
for r in rows:
    assert r.get("exact.ns_per_ray", 0) > 0, r["point"]
    assert r.get("metrics.speedup_vs_exact", 0) > 0, r["point"]
    assert r.get("metrics.submit_ms") is not None, r["point"]
print(f"check_fronts: {len(fronts)} scenes, one front each per error, {len(rows)} points timed")
