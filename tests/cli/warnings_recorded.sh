#!/usr/bin/env bash
# A warning that changes the numbers or voids them is kept with the point, not only on stderr:
# a mesh stored 1e5 from its origin (rounded on import) and an eye inside the object each reach
# the point's metrics.json (`warnings`), results.csv and the report.
set -euo pipefail
occam="$1"
scratch="$2"
rm -rf "$scratch"
mkdir -p "$scratch"
# A tetrahedron of radius about 0.5, 1e5 from the file's origin.
cat >"$scratch/far.obj" <<'OBJ'
v 100000.5 100000.0 100000.0
v 99999.5 100000.5 100000.0
v 99999.5 99999.5 100000.0
v 100000.0 100000.0 100000.7
f 1 2 3
f 1 4 2
f 2 4 3
f 3 4 1
OBJ
common='[impostor]
resolution = 16
[intersect]
method = "curve"
[outputs]
images = false'
printf '[experiment]\nname = "far_mesh"\n[scene]\nobject = "%s"\neye_resolution = 16\n%s\n' \
  "$scratch/far.obj" "$common" >"$scratch/far_mesh.toml"
printf '[experiment]\nname = "eye_inside"\n[scene]\nobject = "procedural:sphere"\neye = [0.1, 0.2, 0.1]\neye_resolution = 16\n%s\n' \
  "$common" >"$scratch/eye_inside.toml"

check() {  # name, pattern the warning holds
  "$occam" run "$scratch/$1.toml" --results "$scratch/results" 2>"$scratch/$1.err" >/dev/null
  grep -q "occam: warning: .*$2" "$scratch/$1.err" || { cat "$scratch/$1.err"; exit 1; }
  /usr/bin/python3 - "$scratch/results/$1" "$2" <<'PY'
import csv, json, pathlib, re, sys
dir, pattern = pathlib.Path(sys.argv[1]), sys.argv[2]
metrics = [json.load(open(f)) for f in dir.glob("*/metrics.json")]
assert metrics, "no point finished"
for m in metrics:
    assert any(re.search(pattern, w) for w in m.get("warnings", [])), m.get("warnings")
rows = list(csv.DictReader(open(dir / "results.csv")))
assert all(re.search(pattern, r["warnings"]) for r in rows), [r.get("warnings") for r in rows]
report = (dir / "report.md").read_text()
assert "## Warnings" in report and re.search(pattern, report), "the report lists no warning"
print(f"{dir.name}: {len(metrics)} point(s) record the warning")
PY
}
check far_mesh "rounded to"
check eye_inside "is inside the object"
