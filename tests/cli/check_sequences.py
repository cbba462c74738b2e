#!/usr/bin/env python3
"""Checks a results folder's frame sequences: each point with frames has reflection, truth and
error PNGs per frame, an animated PNG sequences/<point>.png with one animation frame per frame
(its acTL chunk), shown as an image in the report. Usage: check_sequences.py results/<name> frames"""
import csv
import os
import struct
import sys


def animation_frames(path):
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    at = 8
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        if kind == b"acTL":
            return struct.unpack(">I", data[at + 8:at + 12])[0]
        at += 12 + length
    return 0  # a still PNG


def main(folder, frames):
    report = open(os.path.join(folder, "report.md")).read()
    # The table's points: a folder of an earlier plan may hold others, which the report leaves out.
    with open(os.path.join(folder, "results.csv")) as f:
        table = {row["point"] for row in csv.DictReader(f)}
    points = [p for p in sorted(table) if os.path.isdir(os.path.join(folder, p, "frames"))]
    assert points, f"{folder}: no point wrote frames"
    for p in points:
        names = sorted(os.listdir(os.path.join(folder, p, "frames")))
        assert names == [f"{i:03d}" for i in range(frames)], f"{p}: frames {names}"
        for n in names:
            for part in ("reflection", "truth", "error"):
                image = os.path.join(folder, p, "frames", n, part + ".png")
                assert animation_frames(image) == 0, image
        sequence = os.path.join(folder, "sequences", p + ".png")
        assert animation_frames(sequence) == frames, f"{sequence}: {animation_frames(sequence)} frames"
        assert f"![frames](sequences/{p}.png)" in report, f"report.md does not show {sequence}"
    print(f"check_sequences: {len(points)} points, {frames} frames each")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], int(sys.argv[2]))
