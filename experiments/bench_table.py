#!/usr/bin/env python3
"""Prints a Google Benchmark JSON file's medians as Markdown tables.

Usage: bench_table.py results/reference/intersect_bench.json

Every file gets the plain table (median time, items/s). A file from intersect_bench (rows
BM_EmbreeSameRays/tris:N/res:R beside the methods' rows on the same rays) also gets, per method
row, its ratio to Embree's rays/s at the same triangle count (and for a Vulkan row to the CPU row
of the same camera and method on the same rays), its cells and steps per ray and the
impostor's bytes against the BVH's; then, per method and impostor resolution, the triangle count
from which it overtakes Embree (the smallest measured count where its rays/s exceed Embree's) and
how flat its cost is in triangle count (rays/s at the most triangles over rays/s at the fewest).
Triangle counts are the mesh's actual ones (the rows' `triangles` counter) where the file has them,
else the requested `tris` argument.
"""
import json
import re
import sys

ARGS = re.compile(r"^(?P<family>.+?)/tris:(?P<tris>\d+)/res:(?P<res>\d+)")


def medians(data):
    rows = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median"]
    return rows or [b for b in data["benchmarks"] if b.get("run_type") == "iteration"]


def name_of(b):
    return b["run_name"] if "run_name" in b else b["name"]


def plain_table(rows):
    print("| benchmark | median time | items/s |")
    print("| --- | --- | --- |")
    for b in rows:
        ips = b.get("items_per_second")
        rate = f"{ips / 1e6:.2f} M/s" if ips else ""
        print(f"| {name_of(b)} | {b['real_time']:.2f} {b['time_unit']} | {rate} |")


def triangles(b, requested):
    """The row's actual triangle count, or the requested one where the row does not say."""
    return int(b["triangles"]) if "triangles" in b else requested


def against_embree(rows):
    embree, methods = {}, {}
    for b in rows:
        m = ARGS.match(name_of(b))
        if not m or not b.get("items_per_second"):
            continue
        key = (int(m["tris"]), int(m["res"]))
        if m["family"] == "BM_EmbreeSameRays":
            embree[key] = b
        else:
            methods.setdefault(m["family"], {})[key] = b
    if not embree or not methods:
        return
    print()
    print("| method | triangles | resolution | rays/s | x Embree | x CPU | cells/ray | steps/ray | "
          "impostor MB | BVH MB |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for family in sorted(methods):
        for key in sorted(methods[family]):
            b, e = methods[family][key], embree.get(key)
            ratio = f"{b['items_per_second'] / e['items_per_second']:.2f}" if e else ""
            cpu = methods.get(family.replace("BM_Vulkan/", "BM_Cpu/"), {}).get(key)
            x_cpu = (f"{b['items_per_second'] / cpu['items_per_second']:.2f}"
                     if cpu and family.startswith("BM_Vulkan/") else "")
            bvh = f"{e['bvh_bytes'] / 1e6:.1f}" if e and "bvh_bytes" in e else ""
            cells = f"{b['cells_per_ray']:.1f}" if "cells_per_ray" in b else ""
            steps = f"{b['steps_per_ray']:.1f}" if "steps_per_ray" in b else ""
            imp = f"{b['impostor_bytes'] / 1e6:.1f}" if "impostor_bytes" in b else ""
            print(f"| {family} | {triangles(b, key[0])} | {key[1]} | "
                  f"{b['items_per_second'] / 1e6:.2f} M | {ratio} | {x_cpu} | {cells} | {steps} | {imp} | "
                  f"{bvh} |")
    print()
    print("| method | resolution | overtakes Embree from (triangles) | rays/s at most over at "
          "fewest triangles |")
    print("| --- | --- | --- | --- |")
    for family in sorted(methods):
        for res in sorted({k[1] for k in methods[family]}):
            counts = sorted(k[0] for k in methods[family] if k[1] == res)
            over = [t for t in counts if (t, res) in embree and
                    methods[family][(t, res)]["items_per_second"] >
                    embree[(t, res)]["items_per_second"]]
            rows_at = {t: methods[family][(t, res)] for t in counts}
            crossover = (str(triangles(rows_at[over[0]], over[0])) if over else
                         f"not up to {triangles(rows_at[counts[-1]], counts[-1])}")
            flat = (rows_at[counts[-1]]["items_per_second"] /
                    rows_at[counts[0]]["items_per_second"])
            print(f"| {family} | {res} | {crossover} | {flat:.2f} "
                  f"({triangles(rows_at[counts[-1]], counts[-1])} / "
                  f"{triangles(rows_at[counts[0]], counts[0])}) |")


def main(path):
    data = json.load(open(path))
    rows = medians(data)
    print(f"{data['context'].get('host_name', '?')}, {data['context'].get('num_cpus', '?')} CPUs, "
          f"{data['context'].get('date', '')}")
    print()
    plain_table(rows)
    against_embree(rows)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
