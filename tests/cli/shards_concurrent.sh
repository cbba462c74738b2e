#!/usr/bin/env bash
# Two shards at once into one results folder: no torn or leftover file, each capture computed
# once, and after `occam merge` the same results.csv as one whole run in every non-timing column.
set -euo pipefail
occam="$1"
descriptor="$2"
scratch="$3"
rm -rf "$scratch"
mkdir -p "$scratch"
"$occam" run "$descriptor" --results "$scratch/whole" >/dev/null

"$occam" run "$descriptor" --results "$scratch/sharded" --shard 0/2 >"$scratch/shard0.log" 2>&1 &
first=$!
"$occam" run "$descriptor" --results "$scratch/sharded" --shard 1/2 >"$scratch/shard1.log" 2>&1 &
second=$!
wait "$first" || { cat "$scratch/shard0.log"; exit 1; }
wait "$second" || { cat "$scratch/shard1.log"; exit 1; }
dir="$scratch/sharded/sweep_stride"
# Shards leave the shared tables to merge, and every file they wrote is whole.
[ ! -e "$dir/results.csv" ] && [ ! -e "$dir/manifest.json" ] || { echo "a shard wrote a shared table"; exit 1; }
leftovers=$(find "$dir" -name '*.tmp*' | wc -l)
[ "$leftovers" -eq 0 ] || { echo "temporary files left: $leftovers"; exit 1; }
/usr/bin/python3 - "$dir" <<'PY'
import json, pathlib, sys
files = list(pathlib.Path(sys.argv[1]).rglob("*.json"))
for f in files: json.load(open(f))
shards = [json.load(open(f)) for f in sorted(pathlib.Path(sys.argv[1], "shards").glob("*.json"))]
assert len(shards) == 2, shards
assert [s["stage_runs"]["capture"] for s in shards] == [1, 1], "a capture ran in both shards"
assert sum(s["computed"] for s in shards) == 16, [s["computed"] for s in shards]
print(f"{len(files)} JSON files parse; each shard captured once")
PY
"$occam" merge "$dir" | tee "$scratch/merge.log"
grep -q "16 finished, 0 failed, 0 running, 0 queued, 0 missing" "$scratch/merge.log"
/usr/bin/python3 "$(dirname "$0")/same_results.py" "$scratch/whole/sweep_stride/results.csv" "$dir/results.csv" 16
