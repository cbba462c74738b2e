#!/usr/bin/env python3
"""The refraction experiment's table: each exit method's error against the exact path through
the glass, beside the impostor's own error on the rays the method sends.

    experiments/refraction_table.py results/refraction

Reads the params.json and metrics.json of every point of the folder's plan.json ("refraction" and "metrics", written by
occam run for points with scene.rays = "refract"); prints a Markdown table. Distances are in
world units (the object has bounding radius 1); exit directions in degrees. k is
scene.max_bounces: the exact path's bounce limit and the reflections tir_k follows. "Bounces
agree" is the share of glass pixels whose first stay in the glass took as many internal
reflections, and ended the same way, as the exact path's.
"""
import json
import math
import os
import sys


def fmt(v, digits=4):
    return "n/a" if v is None else f"{v:.{digits}g}"


def pct(num, den):
    return "n/a" if not den else f"{100.0 * num / den:.1f}%"


def ns_per_ray(ms, rays):
    return None if not rays else 1e6 * ms / rays


def main(folder):
    rows = []
    # The points of the folder's last plan: a folder may keep points of earlier descriptors.
    plan = json.load(open(os.path.join(folder, "plan.json")))
    for point in sorted(p["id"] for p in plan["points"]):
        metrics = os.path.join(folder, point, "metrics.json")
        if not os.path.isfile(metrics):
            continue
        m = json.load(open(metrics))
        p = json.load(open(os.path.join(folder, point, "params.json")))
        if "refraction" not in m:
            continue
        rows.append((p, m))
    order = {"single": 0, "wyman05": 1, "back_search": 2, "tir_k": 3, "exact": 4}
    rows.sort(key=lambda r: (r[0]["scene.object"], r[0]["scene.reflector"],
                             -r[0]["scene.eta"], r[0].get("scene.max_bounces", 0),
                             order.get(r[0]["scene.exit"], 9),
                             r[0].get("scene.face_layer_pairs", 0),
                             r[0].get("scene.face_map_camera", "")))
    print("| glass | index | exit | k | glass px | TIR truth / method / agree | bounces agree "
          "| exit point p50 / p99 | exit dir p50 / p99 (deg) | final hit differs from exact "
          "(share) | final hit dist p50 / p99 | impostor coverage | exit ns/ray | face-map "
          "capture ms | exact ns/ray | impostor ns/ray |")
    print("|" + "---|" * 16)
    for p, m in rows:
        r, im = m["refraction"], m["metrics"]
        glass = r["glass_pixels"]
        exit_ns = ns_per_ray(r["exit_method_ms"], glass)
        maps = ("back_search", "wyman05", "tir_k")
        capture = fmt(r["exit_capture_ms"], 3) if p["scene.exit"] in maps else "-"
        exit_name = p["scene.exit"]
        notes = []
        if "scene.face_layer_pairs" in p:
            pairs = p["scene.face_layer_pairs"]
            notes.append(f"{pairs} pair{'s' if pairs > 1 else ''}")
        if p.get("scene.face_map_camera", "pinhole") != "pinhole" or \
                p.get("scene.face_map_capture", "exact") != "exact":
            notes.append(f"{p['scene.face_map_camera']} {p['scene.face_map_capture']} maps")
        if notes:
            exit_name += f" ({', '.join(notes)})"
        print(f"| {p['scene.reflector']} | {1.0 / p['scene.eta']:.2f} | {exit_name} "
              f"| {p.get('scene.max_bounces', '-')} | {glass} "
              f"| {r['tir_truth']} / {r['tir_method']} / {pct(r['tir_agree'], glass)} "
              f"| {pct(r.get('bounce_agree', 0), r.get('bounce_compared', 0))} "
              f"| {fmt(r['exit_point_p50'], 3)} / {fmt(r['exit_point_p99'], 3)} "
              f"| {fmt(math.degrees(r['exit_dir_rad_p50']), 3)} / "
              f"{fmt(math.degrees(r['exit_dir_rad_p99']), 3)} "
              f"| {pct(r['final_hit_disagree'], r['final_hit_agree'] + r['final_hit_disagree'])} "
              f"| {fmt(r['final_hit_p50'], 3)} / {fmt(r['final_hit_p99'], 3)} "
              f"| {fmt(100 * im['coverage'], 4) + '%' if im.get('coverage') is not None else 'n/a'} "
              f"| {fmt(exit_ns, 3)} | {capture} | {fmt(ns_per_ray(r['exact_ms'], glass), 3)} "
              f"| {fmt(im.get('ns_per_ray'), 3)} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: refraction_table.py <results/refraction>")
    main(sys.argv[1])
