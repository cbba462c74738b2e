#!/usr/bin/env python3
"""Two results.csv files hold the same rows in every column that does not measure time.

usage: same_results.py A.csv B.csv ROWS
"""
import csv
import sys

TIMING = {"metrics.time_ms", "metrics.ns_per_ray", "capture.capture_ms", "capture.capture_wall_ms",
          "capture.subdivide_ms"}


def load(path):
    return [{k: v for k, v in r.items() if k not in TIMING} for r in csv.DictReader(open(path))]


a, b, rows = load(sys.argv[1]), load(sys.argv[2]), int(sys.argv[3])
assert len(a) == len(b) == rows, (len(a), len(b), rows)
for x, y in zip(a, b):
    assert x == y, {k: (x[k], y.get(k)) for k in x if x[k] != y.get(k)}
print("results.csv equal in its deterministic columns")
