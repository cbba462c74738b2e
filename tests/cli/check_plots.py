#!/usr/bin/env python3
"""experiments/plot_results.py draws plots a reader can trust, as its plots.json describes them:
on every axis two or more labelled ticks (a log axis spanning less than a decade included), every
legend outside the data, one colour per setting of the varied parameters (no two settings
sharing one), the keys of a [[sweep.zip]] group drawn as one axis in one plot, and an axis or a
capture policy whose values are all the same saying so in words.

Usage: check_plots.py experiments/ results/<zip_sweep> results/<moving_object>"""
import json
import os
import subprocess
import sys

experiments, zipped, moving = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, experiments)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_style import ensure_two_tick_labels, labelled  # noqa: E402

# A log axis from 15 to 180 labels only 10^2 by default; 20 to 30 only minor ticks: two or more
# labels once ensured, counting only the labels inside the view.
fig, ax = plt.subplots()
ax.plot([15.0, 180.0], [20.0, 30.0])
ax.set_xscale("log")
ax.set_yscale("log")
ensure_two_tick_labels(fig)
for axis in (ax.xaxis, ax.yaxis):
    assert len(labelled(axis)) >= 2, labelled(axis)
plt.close(fig)


def flat_text(text):
    return " ".join(text.split())


# Lines that are not a setting: the front and the exact trace, both black.
NOT_SETTINGS = ("Pareto front", "exact trace", "Pasman")


def plotted(folder):
    """Draws `folder`; its plots.json figures by file, its finished rows."""
    for old in [f for f in os.listdir(folder) if f == "plots.json" or f.endswith(".png")]:
        os.remove(os.path.join(folder, old))
    run = subprocess.run(["/usr/bin/python3", os.path.join(experiments, "plot_results.py"), folder],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    figures = {f["file"]: f for f in json.load(open(os.path.join(folder, "plots.json")))["figures"]}
    rows = [json.loads(line) for line in open(os.path.join(folder, "results.jsonl")) if line.strip()]
    for name, figure in figures.items():
        assert os.path.exists(os.path.join(folder, name)), name
        for ax in figure["axes"]:
            for axis in ("xtick_labels", "ytick_labels"):
                assert len(ax[axis]) >= 2, (name, ax["xlabel"], ax["ylabel"], axis, ax[axis])
            assert ax["legend_outside"] in (None, True), (name, ax["ylabel"], "legend over data")
            colour_of = {}
            for s in ax["series"]:
                if not s["label"].startswith(NOT_SETTINGS):
                    colour_of.setdefault(s["label"], s["colour"])
            assert len(set(colour_of.values())) == len(colour_of), (name, colour_of)
    return figures, [r for r in rows if r.get("status") == "ok"]


def settings(rows, keys):
    return {json.dumps([r.get("param." + k) for k in keys]) for r in rows}


# zip_sweep: camera x zip(resolution, stride).
figures, rows = plotted(zipped)
# The zip of tests/data/zip_sweep.toml, its vector (the SPOC's pole) included.
zip_keys = ["impostor.resolution", "intersect.stride_px", "spoc.pole"]
axis = [f for f in figures.values() if f["file"].startswith("axis_")]
assert [f["keys"] for f in axis] == [zip_keys], [(f["file"], f.get("keys")) for f in axis]
assert len(axis[0]["axes"][0]["xtick_labels"]) == len(settings(rows, zip_keys)), axis[0]
# One line per camera, the zip on its x axis; every camera named in the legend.
cameras = sorted({r["param.impostor.camera"] for r in rows})
assert sorted(s["label"] for s in axis[0]["axes"][0]["series"]) == cameras, axis[0]
# The error plot: a colour per camera and zip setting, each named.
front = figures["error_vs_time.png"]["axes"][0]
named = {s["label"] for s in front["series"] if not s["label"].startswith(NOT_SETTINGS)}
assert len(named) == len(settings(rows, ["impostor.camera"] + zip_keys)), named
assert all(any(c in n for c in cameras) and "resolution=" in n for n in named), named

# moving_object: the capture policies, zipped with their k.
figures, rows = plotted(moving)
policy_keys = ["impostor.capture_every_k", "impostor.capture_policy"]
axis = [f for f in figures.values() if f["file"].startswith("axis_")]
assert len(axis) == 1 and sorted(axis[0]["keys"]) == policy_keys, [f.get("keys") for f in axis]
flat = len({(r["metrics.coverage"], r.get("metrics.band_coverage")) for r in rows}) == 1
assert (axis[0]["note"] is not None) == flat, (flat, axis[0]["note"])
assert not flat or flat_text(axis[0]["note"]) == flat_text(axis[0]["axes"][0]["title"]), axis[0]
budget = figures["budget.png"]
lines = budget["axes"][0]["series"]
assert len({s["label"] for s in lines}) == len(rows), lines
frames = [json.loads(line) for line in open(os.path.join(moving, "frames.jsonl")) if line.strip()]
curves = {}
for f in sorted(frames, key=lambda f: f["metrics.frame"]):
    curves.setdefault(f["point"], []).append((f["metrics.coverage"], f["metrics.position_error_all_mean"]))
alike = len({json.dumps(c) for c in curves.values()}) < len(curves)
assert (budget["note"] is not None) == alike, (alike, budget["note"])
assert not alike or flat_text(budget["note"]) in map(flat_text, budget["texts"]), budget
print(f"check_plots: {zipped}: the zip in one plot, {len(named)} settings coloured apart; "
      f"{moving}: {len(lines)} policies, every axis labelled twice, legends outside")
