#!/usr/bin/env python3
"""experiments/plot_results.py draws one Pareto front per scene: on a results folder of two
scenes, fronts.json must hold one front per scene for each error, each the front of that scene's
points alone (no point of another scene on it), and every point of the folder must carry the
exact trace's time and its speedup against it. The error axis is over every truth hit; a point
whose error is undefined (null) is left off that axis and its front, with a note. The same
points with their objects renamed to two meshes of one file name in different folders must
still give two fronts, each named by the folder that tells its mesh apart.

Usage: check_fronts.py plot_results.py results/<name>"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

plot, folder = sys.argv[1], sys.argv[2]


def draw(results):
    run = subprocess.run(["/usr/bin/python3", plot, results], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


draw(folder)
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
        floor = 1e-7 if error == "metrics.position_error_all_mean" else 0.0
        members = [(r["point"], max(r["metrics.ns_per_ray"], 1e-3), max(r[error], floor))
                   for r in rows if r["param.scene.object"] == obj and r.get(error) is not None]
        assert sorted(front) == pareto(members), (scene, error, front, pareto(members))
assert all("metrics.position_error_all_mean" in by_error for by_error in fronts.values()), fronts
for r in rows:
    assert r.get("exact.ns_per_ray", 0) > 0, r["point"]
    assert r.get("metrics.speedup_vs_exact", 0) > 0, r["point"]
    assert r.get("metrics.submit_ms") is not None, r["point"]


def redrawn(edit):
    """The fronts and plots.json of the folder's rows, each changed by `edit`, drawn apart."""
    with tempfile.TemporaryDirectory() as copy:
        shutil.copy(os.path.join(folder, "columns.json"), copy)
        with open(os.path.join(copy, "results.jsonl"), "w") as out:
            for line in open(os.path.join(folder, "results.jsonl")):
                if line.strip():
                    out.write(json.dumps(edit(json.loads(line))) + "\n")
        draw(copy)
        return (json.load(open(os.path.join(copy, "fronts.json"))),
                {f["file"]: f for f in json.load(open(os.path.join(copy, "plots.json")))["figures"]})


# A point whose errors are undefined (no ray hit by both, as with intersect.max_steps = 1) and
# that is the fastest of its scene is left off the error axis and its front, with a note; placed
# at 0 it would be the whole front.
fastest = min(rows, key=lambda r: r["metrics.ns_per_ray"])["point"]


def unmeasured(r):
    if r.get("point") == fastest:
        r.update({"metrics.hits": 0, "metrics.both_hit": 0, "metrics.covered": 0,
                  "metrics.position_error_mean": None, "metrics.position_error_all_mean": None})
    return r


undefined_fronts, undefined_plots = redrawn(unmeasured)
for scene, by_error in undefined_fronts.items():
    assert fastest not in by_error["metrics.position_error_all_mean"], (scene, by_error)
    assert by_error["metrics.position_error_all_mean"], (scene, "an empty front")
note = undefined_plots["error_vs_time.png"].get("note") or ""
assert fastest in note and "undefined" in note, note

# Two meshes named x.obj in folders a/ and b/: the table's rows with their objects renamed.
renamed = dict(zip(sorted(set(object_of.values())), ["/data/a/x.obj", "/data/b/x.obj"]))


def rename(r):
    r["param.scene.object"] = renamed.get(r.get("param.scene.object"), r.get("param.scene.object"))
    return r


twin_fronts, _ = redrawn(rename)
# The same fronts as the first drawing's, under the names that tell the folders apart.
front_of_object = {object_of[by_error[error][0]]: by_error for by_error in fronts.values()
                   for error in by_error}
assert sorted(twin_fronts) == ["a/x.obj", "b/x.obj"], sorted(twin_fronts)
for obj, name in ((o, n[len("/data/"):]) for o, n in renamed.items()):
    assert twin_fronts[name] == front_of_object[obj], (name, twin_fronts[name], front_of_object[obj])
# Keys that say how glass is answered (the exit method and its face maps and bounces) are no
# part of the scene: points that differ in them answer the same rays and share one front.
answered = {}


def answer_differently(r):
    i = answered.setdefault(r.get("point"), len(answered))
    r.update({"param.scene.exit": ["back_search", "tir_k"][i % 2], "param.scene.max_bounces": 1 + i % 3,
              "param.scene.face_layer_pairs": 1 + i % 2})
    return r


exit_fronts, _ = redrawn(answer_differently)
assert sorted(exit_fronts) == sorted(fronts), (sorted(exit_fronts), sorted(fronts))
print(f"check_fronts: {len(fronts)} scenes, one front each per error, {len(rows)} points timed; "
      f"an undefined error left off; two meshes of one file name: {sorted(twin_fronts)}")
