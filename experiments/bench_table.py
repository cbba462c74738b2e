#!/usr/bin/env python3
"""Prints a Google Benchmark JSON file's medians as a Markdown table (items per second).

Usage: bench_table.py results/reference/embree_bench.json
"""
import json
import sys


def main(path):
    data = json.load(open(path))
    rows = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median"]
    if not rows:
        rows = [b for b in data["benchmarks"] if b.get("run_type") == "iteration"]
    print(f"{data['context'].get('host_name', '?')}, {data['context'].get('num_cpus', '?')} CPUs, "
          f"{data['context'].get('date', '')}")
    print()
    print("| benchmark | median time | items/s |")
    print("| --- | --- | --- |")
    for b in rows:
        name = b["run_name"] if "run_name" in b else b["name"]
        ips = b.get("items_per_second")
        print(f"| {name} | {b['real_time']:.2f} {b['time_unit']} | {ips / 1e6:.2f} M/s |" if ips else
              f"| {name} | {b['real_time']:.2f} {b['time_unit']} | |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
