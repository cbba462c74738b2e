#!/usr/bin/env python3
"""Plots for an occam experiment report: error against run time with the Pareto front marked,
one plot per swept parameter, for eye paths the error against eye angle, and for moving
objects the error frame by frame under each capture policy, and for points with frames an
animated strip of each frame's reflection, truth and error (experiments/sequences.py). Reads
<results>/results.jsonl and frames.jsonl by the columns their columns.json lists
(core/store/columns.h), writes PNGs beside them and plots.json, what each shows
(experiments/plot_style.py). Each swept axis has one plot, a [[sweep.zip]] group's keys
together; every plot gives each setting of the varied parameters its own colour and names it
in a legend outside the data.

Usage: plot_results.py results/<experiment>
"""
import json
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_axes import axes_of, axis_plot, is_number, settings, varying  # noqa: E402
from plot_style import Figures, legend_outside, setting_label  # noqa: E402
from sequences import write_sequences  # noqa: E402


class Schema:
    """The columns of a results folder, from its columns.json: every column occam names and every
    family of columns (a prefix: the descriptor's parameters), each with its unit and kind."""

    def __init__(self, folder):
        self.path = os.path.join(folder, "columns.json")
        try:
            with open(self.path) as f:
                doc = json.load(f)
        except OSError as e:
            sys.exit(f"{self.path}: {e.strerror}; `occam merge` writes it again")
        self.columns = doc["columns"]
        self.families = doc["families"]
        self.parameter_prefix = next(p for p, f in self.families.items() if f["kind"] == "parameter")
        self.not_scene_keys = set(doc.get("not_scene_keys", []))

    def __getitem__(self, name):
        """`name`, once the schema says it has such a column: a plot of a column occam renamed
        stops here with both names, not as an empty chart."""
        if name not in self.columns and not any(name.startswith(p) for p in self.families):
            sys.exit(f"{self.path}: no column '{name}' (the plots read it; "
                     f"experiments/plot_results.py and core/store/column_list.h disagree)")
        return name

    def param(self, key):
        """The column of the descriptor key `key`."""
        return self.parameter_prefix + key

    def is_param(self, name):
        return name.startswith(self.parameter_prefix)

    def titled(self, name, title):
        """An axis title with the column's unit, as columns.json gives it."""
        unit = self.columns[self[name]]["unit"]
        return f"{title} ({unit})" if unit else title


# The error axis of the plots: over every truth hit, a miss scoring one bounding radius.
ALL_RAYS_POSITION_ERROR = "metrics.position_error_all_mean"
S = None  # the folder's Schema, read by main
FIGURES = None  # the folder's Figures, written to its plots.json by main


def is_scene_key(column):
    """Whether a parameter column is of the scene a point answers: scene.* and shape.* keys, less
    those that choose how glass is answered (columns.json's not_scene_keys,
    core/experiment/plan/key_rules.h), so that points differing only in them share a front."""
    key = column[len(S.parameter_prefix):]
    return key.split(".")[0] in ("scene", "shape") and key not in S.not_scene_keys


def coloured(rows, keys):
    """Each row's setting of `keys`, a colour per setting and the setting's legend name."""
    of, palette = settings(rows, keys)
    short = [k[len(S.parameter_prefix):] for k in keys]
    return of, palette, {s: setting_label(json.loads(s), short) for s in palette}


def pareto(points):
    """Indices of points no other point beats on both time and error (lower is better)."""
    front = []
    for i, (t, e) in enumerate(points):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for j, (t2, e2) in enumerate(points) if j != i):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def scene_of(row):
    """The scene a point answers: its object, reflector, eye, refractor, shape sizes and frame
    set, every scene.* and shape.* key. Fronts and the exact trace's marker are per scene."""
    keys = sorted(k for k in row if S.is_param(k) and is_scene_key(k))
    return json.dumps([(k, row[k]) for k in keys])


def object_names(objects):
    """A short name per object: the shortest end of it, cut after a '/' or ':', that no other
    object ends with there (procedural:torus is torus; a/x.obj and b/x.obj keep their folders)."""
    objects = sorted(set(objects))

    def ends(o):
        """o's ends, shortest first, and o itself."""
        return [o[i + 1:] for i in reversed(range(len(o))) if o[i] in "/:" and o[i + 1:]] + [o]

    def ends_with(other, end):
        return other == end or any(other.endswith(cut + end) for cut in "/:")

    return {o: next((e for e in ends(o) if not any(ends_with(p, e) for p in objects if p != o)), o)
            for o in objects}


def scene_names(scenes):
    """A short name per scene, one scene per name: its object, and the keys that tell it from
    other scenes of the same object."""
    params = {sc: dict(json.loads(sc)) for sc in scenes}
    obj_key = S.param("scene.object")
    objects = object_names(str(p.get(obj_key, "?")) for p in params.values())
    names, taken = {}, set()
    for sc, p in params.items():
        same = [q for q in params.values() if q.get(obj_key) == p.get(obj_key)]
        varying = sorted(k for k in p if len({json.dumps(q.get(k)) for q in same}) > 1)
        name = ", ".join([objects[str(p.get(obj_key, "?"))]] +
                         [f"{k[len(S.parameter_prefix):]}={p[k]}" for k in varying])
        # Values that print alike (1 and "1") must not merge two scenes' fronts.
        while name in taken:
            name += "'"
        taken.add(name)
        names[sc] = name
    return names


def error_vs_time_plot(folder, rows):
    """Error against the marginal time per ray, one row of panels per scene: each scene's points,
    its own Pareto front, and the exact trace (Embree on the same rays) as a star at error 0.
    Writes fronts.json (each scene's front, by point id) beside the PNG; returns the PNG's name."""
    ns, exact_ns = S["metrics.ns_per_ray"], S["exact.ns_per_ray"]
    # Errors over every truth hit, a miss scoring its penalty (docs/metrics.md): an error over
    # the hits alone would put a method that answers little at the front.
    errors = [("image RMSE vs ground truth", S["metrics.image_rmse"], "linear"),
              (S.titled(ALL_RAYS_POSITION_ERROR, "mean position error, every truth hit"),
               S[ALL_RAYS_POSITION_ERROR], "log")]
    scenes = sorted({scene_of(r) for r in rows})
    names = scene_names(scenes)
    # A colour per setting of the varied parameters that are not the scene's (panels).
    of, palette, names_of = coloured(rows, [k for k in varying(rows, S) if not is_scene_key(k)])
    setting = {id(r): s for r, s in zip(rows, of)}
    fig, axes = plt.subplots(len(scenes), 2, figsize=(11, 4.2 * len(scenes)), squeeze=False)
    fronts, unplaced = {}, []
    for row_axes, sc in zip(axes, scenes):
        members = [r for r in rows if scene_of(r) == sc]
        exact = sorted(r[exact_ns] for r in members if r.get(exact_ns))
        fronts[names[sc]] = {}
        for ax, (title, key, scale) in zip(row_axes, errors):
            floor = 1e-7 if scale == "log" else 0.0
            # An undefined error (null: no ray measured) has no place on the axis nor the front.
            placed = [r for r in members if is_number(r.get(key))]
            unplaced += [(names[sc], key, r[S["point"]]) for r in members if not is_number(r.get(key))]
            xs = [max(r.get(ns) or 0.0, 1e-3) for r in placed]
            ys = [max(r[key], floor) for r in placed]
            for g, colour in palette.items():
                idx = [i for i, r in enumerate(placed) if setting[id(r)] == g]
                if idx:
                    ax.scatter([xs[i] for i in idx], [ys[i] for i in idx], label=names_of[g],
                               s=28, color=colour)
            front = pareto(list(zip(xs, ys)))
            fronts[names[sc]][key] = [placed[i][S["point"]] for i in front]
            ax.plot([xs[i] for i in front], [ys[i] for i in front], "k--", lw=1,
                    label="Pareto front (this scene)")
            if exact and ys:
                x = exact[len(exact) // 2]
                bottom = min(ys) if scale == "linear" else min(ys) / 3
                ax.scatter([x], [0.0 if scale == "linear" else bottom], marker="*", s=160,
                           color="black", zorder=5, clip_on=False,
                           label=f"exact trace (Embree), {x:.0f} ns/ray, error 0")
            ax.set_xscale("log")
            ax.set_yscale(scale)
            ax.set_xlabel(S.titled("metrics.ns_per_ray", "marginal intersection time per ray"))
            ax.set_ylabel(title)
            ax.set_title(names[sc], fontsize=9)
            ax.grid(True, alpha=0.3)
        legend_outside(row_axes[1])
    fig.suptitle("error against run time, per scene (fronts join points of one scene only)")
    note = None
    if unplaced:
        note = "left off, their error undefined (no ray hit by both): " + "; ".join(
            f"{point} ({key[len('metrics.'):]}, {scene})" for scene, key, point in unplaced)
        fig.text(0.01, -0.01, "\n".join(textwrap.wrap(note, 160)), fontsize=8, va="top")
    with open(os.path.join(folder, "fronts.json"), "w") as f:
        json.dump(fronts, f, indent=2)
    return FIGURES.save(fig, "error_vs_time.png", 110, note=note)


def pasman_error(theta_deg, r, d):
    """Pasman's analytic error of an image-with-depth impostor seen at theta from its capture
    direction: (1 - cos 2 theta) * 2 atan(r / d), radians, for radius r at distance d."""
    t = math.radians(theta_deg)
    return (1.0 - math.cos(2.0 * t)) * 2.0 * math.atan(r / d)


def frames_by_point(folder, kind_key):
    """The scored frames of frames.jsonl whose point has `kind_key` (an eye path's or a motion's
    kind), by point id in file order; empty without the file."""
    path = os.path.join(folder, "frames.jsonl")
    if not os.path.exists(path):
        return {}
    by_point = {}
    for line in open(path):
        if not line.strip():
            continue
        f = json.loads(line)
        if f.get(S["metrics.coverage"]) is not None and kind_key in f:
            by_point.setdefault(f[S["point"]], []).append(f)
    return by_point


def eye_angle_plot(folder, points):
    """Coverage, band coverage, position error and PSNR against the eye's angle from the eye the
    impostor was placed for: every point of an eye path on one chart, Pasman's model beside the
    position error. Reads frames.jsonl; returns the file written, or None."""
    by_point = frames_by_point(folder, S.param("scene.eye_path.kind"))
    if not by_point:
        return None
    frames = [f for rows in by_point.values() for f in rows]
    # A dolly keeps the angle at 0: its curves run against the eye's distance instead.
    angle, ratio = S["metrics.eye_angle_deg"], S["metrics.eye_distance_ratio"]
    obj_key, camera_key = S.param("scene.object"), S.param("impostor.camera")
    by_angle = any(f[angle] > 1e-9 for f in frames)
    x_key = angle if by_angle else ratio
    objects = sorted({f.get(obj_key, "") for f in frames})
    short_objects = object_names(objects)
    # A colour per setting of the varied parameters but the object's (a line style per object).
    mine = [p for p in points if p[S["point"]] in by_point]
    of, palette, names_of = coloured(mine, [k for k in varying(mine, S) if k != obj_key])
    setting = {p[S["point"]]: s for p, s in zip(mine, of)}
    styles = ["-", "--", ":", "-."]
    panels = [(S["metrics.coverage"], "coverage"), (S["metrics.band_coverage"], "band coverage"),
              (S[ALL_RAYS_POSITION_ERROR],
               S.titled(ALL_RAYS_POSITION_ERROR, "mean position error, every truth hit")),
              (S["metrics.image_psnr_db"], S.titled("metrics.image_psnr_db", "reflection PSNR"))]
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
    order = lambda item: (item[1][0].get(obj_key, ""), item[1][0].get(camera_key, ""), item[0])
    for point, rows in sorted(by_point.items(), key=order):
        rows.sort(key=lambda f: f[x_key])
        r0 = rows[0]
        obj = r0.get(obj_key, "")
        if point not in setting:
            continue
        name = names_of[setting[point]]
        if len(objects) > 1:
            name += f" on {short_objects[obj]}"
        for ax, (key, title) in zip(axes.flat, panels):
            pts = [(f[x_key], f.get(key)) for f in rows if f.get(key) is not None]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=3,
                    color=palette[setting[point]],
                    ls=styles[objects.index(obj) % len(styles)], label=f"{name} ({point[:6]})")
    for ax, (key, title) in zip(axes.flat, panels):
        ax.set_xlabel("eye angle from the placement eye (deg)" if by_angle
                      else "eye distance / placement eye distance")
        ax.set_ylabel(title)
        ax.grid(True, alpha=0.3)
    legend_outside(axes[0][1], handles=axes[0][0].get_lines(),
                   labels=[line.get_label() for line in axes[0][0].get_lines()])
    if by_angle:
        radius, distance = S["view.bounding_radius"], S["view.centre_distance"]
        models = sorted({(p[radius], p[distance]) for p in points
                         if p.get(radius) and p.get(distance)})
        top = max(f[angle] for f in frames)
        twin = axes[1][0].twinx()
        for r, d in models:
            xs = [top * i / 100.0 for i in range(101)]
            twin.plot(xs, [pasman_error(x, r, d) for x in xs], "k--", lw=1,
                      label=f"Pasman (1 - cos 2θ)·2·atan(r/d), r={r:.2f}, d={d:.2f}")
        twin.set_ylabel("Pasman model error (rad)")
        twin.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.0, -0.16))
    fig.suptitle("error against eye angle: one capture per point, reused for every frame")
    return FIGURES.save(fig, "eye_angle.png", 100)


def budget_plot(folder, points):
    """Coverage and position error frame by frame for each point of a moving object, the frames
    that captured marked: how error builds up between captures under each policy. Reads
    frames.jsonl; returns the file written, or None."""
    by_point = frames_by_point(folder, S.param("scene.motion.kind"))
    if not by_point:
        return None
    frame, recaptured = S["metrics.frame"], S["metrics.recaptured"]
    panels = [(S["metrics.coverage"], "coverage"),
              (S[ALL_RAYS_POSITION_ERROR],
               S.titled(ALL_RAYS_POSITION_ERROR, "mean position error, every truth hit")),
              (S["metrics.frame_ms"], S.titled("metrics.frame_ms", "frame time: capture + search"))]
    fig, axes = plt.subplots(1, 3, figsize=(17, 4.5))
    # A colour per setting of every varied parameter (camera, its parameters, motion, policy).
    mine = [p for p in points if p[S["point"]] in by_point]
    of, palette, names_of = coloured(mine, varying(mine, S))
    setting = {p[S["point"]]: s for p, s in zip(mine, of)}
    curves = {}
    for point, rows in sorted(by_point.items(), key=lambda item: setting.get(item[0], "")):
        if point not in setting:
            continue
        rows.sort(key=lambda f: f[frame])
        name = names_of[setting[point]]
        curves.setdefault(json.dumps([[f[k] for f in rows] for k, _ in panels[:2]]), []).append(name)
        for ax, (key, _) in zip(axes, panels):
            ax.plot([f[frame] for f in rows], [f[key] for f in rows], "-", label=name,
                    color=palette[setting[point]])
            shot = [f for f in rows if f.get(recaptured)]
            ax.plot([f[frame] for f in shot], [f[key] for f in shot], "o",
                    color=palette[setting[point]], ms=4, label="_captured")
    for ax, (_, title) in zip(axes, panels):
        ax.set_xlabel("frame (dots: the impostor was captured at this frame)")
        ax.set_ylabel(title)
        ax.grid(True, alpha=0.3)
    legend_outside(axes[-1], title="setting")
    # Curves that coincide hide each other: say which, in words.
    same = ["; ".join(names) for names in curves.values() if len(names) > 1]
    note = ("the same coverage and position error on every frame: " + " | ".join(same)) if same else None
    if note:
        fig.text(0.01, -0.02, "\n".join(textwrap.wrap(note, 180)), fontsize=8, va="top")
    fig.suptitle("a moving object: error between captures, by capture policy")
    return FIGURES.save(fig, "budget.png", 100, note=note)


def main(folder):
    global S
    S = Schema(folder)
    rows = [json.loads(line) for line in open(os.path.join(folder, "results.jsonl")) if line.strip()]
    coverage = S["metrics.coverage"]
    # Points with no ground-truth hits have no coverage (null): nothing to plot for them.
    rows = [r for r in rows if r.get(S["status"]) == "ok" and r.get(coverage) is not None]
    if not rows:
        print("plot_results: no finished points with ground truth; no plots")
        return
    global FIGURES
    FIGURES = Figures(folder)
    written = [error_vs_time_plot(folder, rows)]
    # One plot per swept axis (a zip group is one axis) with a number among its values.
    keys = varying(rows, S)
    for cols, order in axes_of(folder, rows, S):
        if any(is_number(r[c]) for r in rows for c in cols if c in r):
            written.append(axis_plot(FIGURES, S, rows, cols, order, keys))
    for extra in (eye_angle_plot(folder, rows), budget_plot(folder, rows)):
        if extra:
            written.append(extra)
    FIGURES.write()
    sequences = write_sequences(folder, {r[S["point"]] for r in rows})
    if sequences:
        written.append(f"{len(sequences)} animated sequences in sequences/")
    print("plot_results: wrote " + ", ".join(written))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
