#!/usr/bin/env python3
"""An independent recomputation of one point's shares from its own files: rays.npy (per secondary
ray), reference.npy (per reference texel) and metrics.json. It rebuilds the reference camera's
projection, the band (coverage and depth edges, widened), the hidden set (the recorded first
surface against the distance to the truth point), the band's width and the hit tolerance from
their units, covered hits (within the tolerance, on the truth's object), wrong surfaces (the other
hits of truth rays), the hidden credit (a hidden truth point counts only where the answer is hidden
too, or on the truth's own surface), false hits and the position errors over the rays both hit and
over every truth hit (a miss scoring one bounding radius) with numpy alone, and requires the
counts, shares and errors of metrics.json exactly. The records hold no ray origins nor normals:
the t, angle, normal and pixel errors are not recomputed.

usage: metrics_crosscheck.py RESULTS_DIR   (every point folder with rays.npy is checked)
"""
import csv
import json
import math
import os
import sys

import numpy as np


def unit(v):
    return v * (1.0 / np.sqrt(np.dot(v, v)))  # as glm::normalize


def project(cam, points):
    """Pixel coordinates and a validity mask of world points in the pinhole `cam`."""
    eye, look, up = (np.array(cam[k], dtype=np.float64) for k in ("position", "look_at", "up"))
    forward = unit(look - eye)
    right = unit(np.cross(forward, up))
    down = np.cross(forward, right)
    d = points - eye
    x, y, z = (d[:, 0] * a[0] + d[:, 1] * a[1] + d[:, 2] * a[2] for a in (right, down, forward))
    fy = 0.5 * cam["height"] / np.tan(0.5 * cam["fov_y_deg"] * np.pi / 180.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        px = fy * (x / z) + 0.5 * cam["width"]
        py = fy * (y / z) + 0.5 * cam["height"]
    ok = (z >= cam["near"]) & (z <= cam["far"]) & np.isfinite(px) & np.isfinite(py)
    return px, py, ok


def band_of(covered, depth, jump, k):
    """Texels within k (Chebyshev) of a texel whose 4-neighbour differs in coverage or depth."""
    edge = np.zeros(covered.shape, dtype=bool)
    for axis in (0, 1):
        a = [slice(None)] * 2
        b = [slice(None)] * 2
        a[axis], b[axis] = slice(None, -1), slice(1, None)
        a, b = tuple(a), tuple(b)
        step = np.abs(depth[a] - depth[b]) > jump  # float32, as the C++ compares
        differs = (covered[a] != covered[b]) | (covered[a] & step)
        edge[a] |= differs
        edge[b] |= differs
    band = edge.copy()
    h, w = covered.shape
    padded = np.pad(edge, k)
    for dy in range(-k, k + 1):
        for dx in range(-k, k + 1):
            band |= padded[k + dy:k + dy + h, k + dx:k + dx + w]
    return band


INTEGERS = ("pixel", "truth_object", "method_object")
MISS_PENALTY_RADII = 1.0  # core/metrics/miss_penalty.h: a miss's position error


def summary(errors):
    """Mean summed in ray order and nearest-rank 95th percentile, as core/metrics/error_samples.cpp;
    None (null) for no rays."""
    if not errors:
        return None, None
    total = 0.0
    for e in errors:
        total += e
    k = min(len(errors) - 1, math.ceil(0.95 * len(errors)) - 1)
    return total / len(errors), sorted(errors)[k]


def load_records(path, flags):
    """The file's records: flags bool, the eye pixel uint32, the rest float64 (docs/store.md)."""
    records = np.load(path)
    for name in records.dtype.names:
        want = np.dtype(bool if name in flags else np.uint32 if name in INTEGERS else np.float64)
        assert records.dtype[name] == want, f"{path}: field {name} is {records.dtype[name]}, expected {want}"
    return records


def check(point_dir):
    doc = json.load(open(os.path.join(point_dir, "metrics.json")))
    m, ref = doc["metrics"], doc["reference"]
    rays = load_records(os.path.join(point_dir, "rays.npy"),
                        ("truth_hit", "method_hit", "in_band", "hidden", "answer_hidden", "same_surface"))
    cam = ref["camera_params"]
    texels = load_records(os.path.join(point_dir, "reference.npy"), ("covered",))
    covered = texels["covered"].reshape(cam["height"], cam["width"])
    depth = texels["depth"].astype(np.float32).reshape(covered.shape)

    pixels = rays["pixel"]
    assert np.all(np.diff(pixels.astype(np.int64)) > 0), \
        f"{point_dir}: rays.npy's pixels are not distinct and in row-major order"

    r = ref["bounding_radius"]
    truth = rays["truth_hit"]
    hit = rays["method_hit"]
    xt = np.stack([rays["truth_x"], rays["truth_y"], rays["truth_z"]], axis=1)
    xm = np.stack([rays["method_x"], rays["method_y"], rays["method_z"]], axis=1)

    # Lengths in their units: bounding radii, or texels of the point's impostor resolution.
    def world(value, unit):
        return value * (r if unit == "bounding_radii" else ref["impostor_texel_footprint"])

    band_width = world(ref["band_width"], ref["band_unit"])
    tolerance = world(ref["hit_tolerance"], ref["hit_tolerance_unit"])
    texels = 0 if band_width <= 0 else max(1, int(np.floor(band_width / ref["texel_footprint"] + 0.5)))
    lengths = {"band_width_world": band_width, "band_texels": texels, "hit_tolerance_world": tolerance}
    recorded = {"band_width_world": ref["band_width_world"], "band_texels": ref["band_texels"],
                "hit_tolerance_world": m["hit_tolerance_world"]}
    band = band_of(covered, depth, np.float32(ref["band_depth_jump"] * r), texels)
    px, py, ok = project(cam, xt)
    ix, iy = np.floor(np.where(ok, px, -1)).astype(np.int64), np.floor(np.where(ok, py, -1)).astype(np.int64)
    inside = ok & (ix >= 0) & (iy >= 0) & (ix < cam["width"]) & (iy < cam["height"])
    in_band = np.zeros(len(rays), dtype=bool)
    in_band[inside] = band[iy[inside], ix[inside]]
    in_band &= truth

    c = np.array(ref["centre"], dtype=np.float64)
    d = xt - c
    distance = np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2])
    hidden = truth & (rays["first_surface"] < distance - ref["visibility_eps"] * r)

    e = xm - xt
    error = np.sqrt(e[:, 0] * e[:, 0] + e[:, 1] * e[:, 1] + e[:, 2] * e[:, 2])
    both = truth & hit
    same_object = rays["method_object"] == rays["truth_object"]
    correct = both & (error <= tolerance) & same_object
    wrong_surface = both & ~correct

    # A hidden truth point is credited only where the answer lies behind the occluder too: hidden
    # from the centre itself (its recorded first surface, traced where the truth is hidden and the
    # method hits), or on the truth's own surface.
    a = xm - c
    answer_distance = np.sqrt(a[:, 0] * a[:, 0] + a[:, 1] * a[:, 1] + a[:, 2] * a[:, 2])
    answer_hidden = hidden & hit & (rays["answer_first_surface"] < answer_distance - ref["visibility_eps"] * r)
    hidden_credit = correct & hidden & (answer_hidden | rays["same_surface"])

    def share(a, b):
        return None if b == 0 else a / b

    found = {
        "truth_hits": int(truth.sum()), "truth_misses": int((~truth).sum()), "hits": int(hit.sum()),
        "both_hit": int(both.sum()),
        "band_truth_hits": int(in_band.sum()), "hidden_truth_hits": int(hidden.sum()),
        "covered": int(correct.sum()), "band_covered": int((correct & in_band).sum()),
        "hidden_covered": int(hidden_credit.sum()), "false_hits": int((hit & ~truth).sum()),
        "wrong_surfaces": int(wrong_surface.sum()),
    }
    # Every truth hit is covered, a wrong surface or missed, once.
    assert found["covered"] + found["wrong_surfaces"] + int((truth & ~hit).sum()) == found["truth_hits"]
    found["coverage"] = share(found["covered"], found["truth_hits"])
    found["hit_rate"] = share(found["both_hit"], found["truth_hits"])
    found["band_coverage"] = share(found["band_covered"], found["band_truth_hits"])
    found["hidden_coverage"] = share(found["hidden_covered"], found["hidden_truth_hits"])
    found["false_hit_rate"] = share(found["false_hits"], found["truth_misses"])
    found["wrong_surface_rate"] = share(found["wrong_surfaces"], found["truth_hits"])
    radii = [float(v) / r for v in error]
    hits_only = [radii[i] for i in np.flatnonzero(both)]
    every = [min(radii[i], MISS_PENALTY_RADII) if hit[i] else MISS_PENALTY_RADII
             for i in np.flatnonzero(truth)]
    found["position_error_mean"], found["position_error_p95"] = summary(hits_only)
    found["position_error_all_mean"], found["position_error_all_p95"] = summary(every)
    wrong = {k: (v, m.get(k)) for k, v in found.items() if m.get(k) != v}
    wrong.update({k: (v, recorded[k]) for k, v in lengths.items() if recorded[k] != v})
    # The flags recorded per ray must be those recomputed here, ray for ray.
    if not np.array_equal(in_band, rays["in_band"]):
        wrong["in_band rays"] = int((in_band != rays["in_band"]).sum())
    if not np.array_equal(hidden, rays["hidden"]):
        wrong["hidden rays"] = int((hidden != rays["hidden"]).sum())
    if not np.array_equal(answer_hidden, rays["answer_hidden"]):
        wrong["answer_hidden rays"] = int((answer_hidden != rays["answer_hidden"]).sum())
    if np.any(rays["same_surface"] & ~(truth & hit)):
        wrong["same_surface without both hits"] = int((rays["same_surface"] & ~(truth & hit)).sum())
    return found, wrong


def main(results):
    # The table's points: a folder of an earlier plan may hold others, of another format.
    with open(os.path.join(results, "results.csv")) as f:
        table = {row["point"] for row in csv.DictReader(f)}
    points = sorted(p for p in table if os.path.exists(os.path.join(results, p, "rays.npy")))
    assert points, f"no point with rays.npy under {results}"
    failed = False
    for p in points:
        found, wrong = check(os.path.join(results, p))
        print(f"{p}: coverage {found['covered']}/{found['truth_hits']}, band {found['band_covered']}/"
              f"{found['band_truth_hits']}, hidden {found['hidden_covered']}/{found['hidden_truth_hits']}, "
              f"false hits {found['false_hits']}/{found['truth_misses']}, wrong surfaces "
              f"{found['wrong_surfaces']}/{found['truth_hits']}, position error (every truth hit) "
              f"{found['position_error_all_mean']}" + (f"; DIFFERS {wrong}" if wrong else ""))
        failed |= bool(wrong)
    if failed:
        sys.exit(1)
    print(f"metrics.json agrees exactly with the recomputation for {len(points)} point(s)")


if __name__ == "__main__":
    main(sys.argv[1])
