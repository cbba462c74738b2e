#!/usr/bin/env python3
"""experiments/plot_results.py reads a results folder's columns by its columns.json: it plots a
copy of the folder as written, stops with the file and the column's name when columns.json
lacks a column it plots, finds the swept parameters by the family columns.json calls
"parameter", and stops naming columns.json when there is none.

Usage: check_plot_columns.py plot_results.py results/<name>"""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile

plot, store = sys.argv[1], sys.argv[2]


def plotted(folder):
    """Runs the plot script on `folder`: (exit status, its output, the PNGs it left)."""
    for png in glob.glob(os.path.join(folder, "*.png")):
        os.remove(png)
    run = subprocess.run(["/usr/bin/python3", plot, folder], capture_output=True, text=True)
    pngs = sorted(os.path.basename(p) for p in glob.glob(os.path.join(folder, "*.png")))
    return run.returncode, run.stdout + run.stderr, pngs


def edit_columns(folder, change):
    path = os.path.join(folder, "columns.json")
    with open(path) as f:
        doc = json.load(f)
    change(doc)
    with open(path, "w") as f:
        json.dump(doc, f)


with tempfile.TemporaryDirectory() as scratch:
    folder = os.path.join(scratch, "store")
    shutil.copytree(store, folder)
    status, out, pngs = plotted(folder)
    assert status == 0, out
    assert "error_vs_time.png" in pngs and "axis_intersect_stride_px.png" in pngs, (pngs, out)

    # A column the plots read, gone from the schema: named, no plot drawn without it.
    edit_columns(folder, lambda doc: doc["columns"].pop("metrics.ns_per_ray"))
    status, out, pngs = plotted(folder)
    assert status != 0 and "columns.json: no column 'metrics.ns_per_ray'" in out, out
    assert "error_vs_time.png" not in pngs, pngs

    # The parameters are the family columns.json calls so: under another prefix, no axis plots.
    shutil.rmtree(folder)
    shutil.copytree(store, folder)
    edit_columns(folder, lambda doc: doc["families"].update(
        {"setting.": doc["families"].pop("param.")}))
    status, out, pngs = plotted(folder)
    assert status == 0, out
    assert "error_vs_time.png" in pngs and not any(p.startswith("axis_") for p in pngs), pngs

    os.remove(os.path.join(folder, "columns.json"))
    status, out, pngs = plotted(folder)
    assert status != 0 and "columns.json: No such file" in out, out
print("plot_results.py reads the folder's columns.json")
