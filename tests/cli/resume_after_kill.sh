#!/usr/bin/env bash
# Kill a sweep with SIGKILL in the middle, rerun it, and compare its results.csv with an
# uninterrupted run's in every column that does not measure time. Also checks that the rerun
# computed only the points the killed run had not finished.
set -euo pipefail
occam="$1"
descriptor="$2"
scratch="$3"
rm -rf "$scratch"
mkdir -p "$scratch"
heavier=(--set scene.eye_resolution=192)  # long enough per point for the kill to land mid-sweep
"$occam" run "$descriptor" --results "$scratch/whole" "${heavier[@]}" >/dev/null

dir="$scratch/killed/sweep_stride"
finished=0
for attempt in 1 2 3; do
  rm -rf "$scratch/killed"
  "$occam" run "$descriptor" --results "$scratch/killed" "${heavier[@]}" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 1 2000); do
    done_points=$( (find "$dir" -name metrics.json 2>/dev/null || true) | wc -l)
    [ "$done_points" -ge 3 ] && break
    sleep 0.01
  done
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  finished=$( (find "$dir" -name metrics.json 2>/dev/null || true) | wc -l)
  [ "$finished" -ge 1 ] && [ "$finished" -lt 16 ] && break
done
echo "killed after $finished of 16 points"
[ "$finished" -ge 1 ] && [ "$finished" -lt 16 ] || { echo "the kill did not land mid-sweep ($finished)"; exit 1; }
# No half-written files: every metrics.json parses.
for f in $(find "$dir" -name metrics.json); do /usr/bin/python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$f"; done

"$occam" run "$descriptor" --results "$scratch/killed" "${heavier[@]}" >/dev/null
/usr/bin/python3 - "$dir/manifest.json" "$finished" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); finished = int(sys.argv[2])
assert m["skipped"] == finished and m["computed"] == 16 - finished, m
print(f"rerun computed {m['computed']}, skipped {m['skipped']}")
PY
/usr/bin/python3 "$(dirname "$0")/same_results.py" "$scratch/whole/sweep_stride/results.csv" "$dir/results.csv" 16
