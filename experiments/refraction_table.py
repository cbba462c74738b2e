#!/usr/bin/env python3
"""The refraction experiment's table: each exit method's error against the exact path through
the glass, beside the impostor's own error on the rays the method sends.

    experiments/refraction_table.py results/refraction

Reads the params.json and metrics.json of every point of the folder's plan.json ("refraction" and "metrics", written by
occam run for points with scene.rays = "refract"); prints a Markdown table. Distances are in
world units (the object has bounding radius 1); exit directions in degrees. k is
scene.max_bounces: the exact path's bounce limit and the reflections tir_k follows. "Bounces
agree" is the share of glass pixels whose first stay in the glass took as many internal
reflections, and ended the same way, as the exact path's. "Truth" is the surface the exact path
traced: the closed form of a glass sphere or torus ("analytic sphere", "analytic torus", with
metrics.truth = "analytic"), or the glass's mesh through Embree ("Embree mesh").

A second table splits each point's glass pixels by impact band: how near the glass's rim the eye
ray passes (its closest approach to the centre of the glass's bounding sphere over that sphere's
radius; a sphere's rim is 1), with the TIR share and the exit errors of each band.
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
    names = [exit_label(p) for p, _ in rows]
    print("| glass | truth | index | exit | k | glass px | TIR truth / method / agree | bounces agree "
          "| exit point p50 / p99 | exit dir p50 / p99 (deg) | final hit differs from exact "
          "(share) | final hit dist p50 / p99 | impostor coverage | exit ns/ray | face-map "
          "capture ms | exact ns/ray | impostor ns/ray |")
    print("|" + "---|" * 17)
    for (p, m), exit_name in zip(rows, names):
        r, im = m["refraction"], m["metrics"]
        glass = r["glass_pixels"]
        exit_ns = ns_per_ray(r["exit_method_ms"], glass)
        maps = ("back_search", "wyman05", "tir_k")
        capture = fmt(r["exit_capture_ms"], 3) if p["scene.exit"] in maps else "-"
        print(f"| {p['scene.reflector']} | {r.get('truth', 'n/a')} | {1.0 / p['scene.eta']:.2f} "
              f"| {exit_name} "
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
    print()
    print("By impact band (eye ray's closest approach to the glass's centre over its bounding "
          "radius; largest impact of each point in brackets):")
    print()
    print("| glass | truth | index | exit | k | impact band | glass px | compared "
          "| TIR truth / method | exit point p50 / p99 | exit dir p50 / p99 (deg) |")
    print("|" + "---|" * 11)
    for (p, m), exit_name in zip(rows, names):
        r = m["refraction"]
        for b in r.get("impact_bands", []):
            px = b["glass_pixels"]
            closed = "]" if b["impact_hi"] >= 1.0 else ")"

            print(f"| {p['scene.reflector']} | {r.get('truth', 'n/a')} "
                  f"| {1.0 / p['scene.eta']:.2f} | {exit_name} "
                  f"| {p.get('scene.max_bounces', '-')} "
                  f"| [{b['impact_lo']:g}, {b['impact_hi']:g}{closed} ({r['impact_max']:.3f}) "
                  f"| {px} | {b['compared']} "
                  f"| {pct(b['tir_truth'], px)} / {pct(b['tir_method'], px)} "
                  f"| {band_error(b, 'exit_point_p50')} / {band_error(b, 'exit_point_p99')} "
                  f"| {band_error(b, 'exit_dir_rad_p50', math.degrees)} / "
                  f"{band_error(b, 'exit_dir_rad_p99', math.degrees)} |")


def band_error(band, key, unit=lambda v: v):
    """An error of a band, n/a where no pixel of it left the glass by both paths."""
    return fmt(unit(band[key]), 3) if band["compared"] else "n/a"


def exit_label(p):
    """The exit method, with its face-map pairs and a non-pinhole or raster capture."""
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
    return exit_name


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: refraction_table.py <results/refraction>")
    main(sys.argv[1])
