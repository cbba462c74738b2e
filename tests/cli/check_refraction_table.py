#!/usr/bin/env python3
"""experiments/refraction_table.py on a run of a glass sphere and torus seen whole: each row names
its truth, the band table reaches the rim, the exact path through the sphere reflects totally in
no band, and wyman05's TIR share is given band by band.

    check_refraction_table.py <refraction_table.py> <results folder>
"""
import subprocess
import sys


def rows(lines, header_start):
    """The data rows of the Markdown table whose header starts with `header_start`."""
    start = next((i for i, line in enumerate(lines) if line.startswith(header_start)), None)
    if start is None:
        sys.exit(f"no table with header {header_start!r} in:\n" + "\n".join(lines))
    out = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        out.append([c.strip() for c in line.strip("|").split("|")])
    return lines[start].strip("|").split("|"), out


def main(script, folder):
    text = subprocess.run([sys.executable, script, folder], check=True, capture_output=True,
                          text=True).stdout
    lines = text.splitlines()
    problems = []
    _, main_rows = rows(lines, "| glass | truth |")
    truths = {(r[0], r[1]) for r in main_rows}
    if truths != {("sphere", "analytic sphere"), ("torus", "analytic torus")}:
        problems.append(f"truth column: {sorted(truths)}")
    _, band_rows = rows(lines, "| glass | truth | index | exit | k | impact band |")
    seen = {}
    for r in band_rows:
        glass, truth, _, exit_name, _, band, px, _, tir = r[:9]
        seen.setdefault((glass, exit_name), []).append((band, int(px), tir))
    for (glass, exit_name), bands in seen.items():
        names = [b[0].split(" (")[0] for b in bands]
        if names != ["[0, 0.5)", "[0.5, 0.8)", "[0.8, 0.95)", "[0.95, 1]"]:
            problems.append(f"{glass} {exit_name}: bands {names}")
        if bands[-1][1] == 0:
            problems.append(f"{glass} {exit_name}: no glass pixel above impact 0.95")
        if glass == "sphere":
            for band, px, tir in bands:
                truth_share, method_share = tir.split(" / ")
                if truth_share not in ("0.0%", "n/a"):
                    problems.append(f"sphere {exit_name} {band}: exact TIR {truth_share}")
                if exit_name == "exact" and method_share not in ("0.0%", "n/a"):
                    problems.append(f"sphere exact {band}: TIR {method_share}")
    if ("sphere", "wyman05") not in seen:
        problems.append("no wyman05 row for the sphere")
    if problems:
        print(text)
        sys.exit("\n".join(problems))
    print(f"ok: {len(band_rows)} band rows")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: check_refraction_table.py <refraction_table.py> <results folder>")
    main(sys.argv[1], sys.argv[2])
