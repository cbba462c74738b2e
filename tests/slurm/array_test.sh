#!/usr/bin/env bash
# occam submit against a real slurmctld and slurmd: a 2-task array, one task cancelled mid-run,
# a resubmission that runs only the unfinished shard, and a merged results.csv equal to a local
# run's in every non-timing column. Then a 3-shard submission under MaxArraySize = 2, which must
# be cut into two arrays.
set -euo pipefail
occam="$1"
descriptor="$2"
scratch="$3"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/cluster.sh"
rm -rf "$scratch"
start=$(date +%s)
slurm_start "$scratch/cluster" 2
echo "cluster up in $(( $(date +%s) - start )) s"
results="$scratch/results"
dir="$results/sweep_stride"
heavier=(--set scene.eye_resolution=512)  # long enough per point for the cancel to land mid-task

"$occam" run "$descriptor" --results "$scratch/local" "${heavier[@]}" >/dev/null

"$occam" submit "$descriptor" --slurm --results "$results" "${heavier[@]}" | tee "$scratch/submit1.log"
grep -q "2 of 2 shards to run, in 1 array(s) (MaxArraySize 2)" "$scratch/submit1.log"
job=$(sed -n 's/^submitted job array \([0-9]*\) (--array=0-1,.*/\1/p' "$scratch/submit1.log")
[ -n "$job" ] || { echo "no job id printed"; exit 1; }

# Cancel shard 1 once it has finished a point and before it finishes all of them.
mapfile -t ids < <("$occam" run "$descriptor" --shard 1/2 --dry-run "${heavier[@]}" |
                   sed -n 's/^  \([0-9a-f]\{16\}\) .*/\1/p')
[ "${#ids[@]}" -eq 8 ] || { echo "shard 1 has ${#ids[@]} points, expected 8"; exit 1; }
# While the tasks run, status finds them through squeue.
for _ in $(seq 1 600); do
  timeout 10 squeue -h -t RUNNING -o %i | grep -q "^${job}_1$" && break
  sleep 0.1
done
"$occam" status "$dir" | tee "$scratch/status_running.log"
grep -Eq "finished, 0 failed, [1-9][0-9]* running" "$scratch/status_running.log"
count_finished() { local n=0 id; for id in "${ids[@]}"; do [ -f "$dir/$id/metrics.json" ] && n=$((n + 1)); done; echo $n; }
for _ in $(seq 1 6000); do
  [ "$(count_finished)" -ge 1 ] && break
  sleep 0.05
done
scancel "${job}_1"
slurm_wait 300
done_before=$(count_finished)
echo "shard 1 cancelled after $done_before of 8 points"
[ "$done_before" -ge 1 ] && [ "$done_before" -lt 8 ] || { echo "the cancel did not land mid-task"; exit 1; }
timeout 10 scontrol show job "${job}_1" | grep -q "JobState=CANCELLED"
timeout 10 scontrol show job "${job}_0" | grep -q "JobState=COMPLETED"

"$occam" status "$dir" | tee "$scratch/status.log"
grep -q "16 points: $((8 + done_before)) finished, 0 failed, 0 running" "$scratch/status.log"

# The same submission again: only shard 1, whose task skips the points already finished.
"$occam" submit "$descriptor" --slurm --results "$results" "${heavier[@]}" | tee "$scratch/submit2.log"
grep -q "1 of 2 shards to run, in 1 array(s)" "$scratch/submit2.log"
grep -q "^submitted job array [0-9]* (--array=1," "$scratch/submit2.log"
slurm_wait 300
/usr/bin/python3 - "$dir/shards/1-of-2.json" "$done_before" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); before = int(sys.argv[2])
assert m["skipped"] == before and m["computed"] == 8 - before and m["failed"] == 0, m
print(f"resubmitted shard computed {m['computed']}, skipped {m['skipped']}")
PY
"$occam" merge "$dir" | tee "$scratch/merge.log"
grep -q "16 finished, 0 failed, 0 running, 0 queued, 0 missing" "$scratch/merge.log"
/usr/bin/python3 "$here/../cli/same_results.py" "$scratch/local/sweep_stride/results.csv" "$dir/results.csv" 16
"$occam" submit "$descriptor" --slurm --results "$results" "${heavier[@]}" | grep -q "nothing to submit"

# Three shards under MaxArraySize = 2: arrays 0-1 and 2 (offset 2), every point computed once.
"$occam" submit "$descriptor" --slurm --results "$scratch/split" --shards 3 | tee "$scratch/split.log"
grep -q "3 of 3 shards to run, in 2 array(s) (MaxArraySize 2)" "$scratch/split.log"
[ "$(grep -c "^submitted job array" "$scratch/split.log")" -eq 2 ]
grep -q "(--array=0, shards 2 to 2)" "$scratch/split.log"
slurm_wait 300
# Into a file, as above: `| grep -q` would close the pipe on occam's report lines after the match.
"$occam" merge "$scratch/split/sweep_stride" > "$scratch/split_merge.log"
grep -q "16 finished, 0 failed, 0 running, 0 queued, 0 missing" "$scratch/split_merge.log"
/usr/bin/python3 - "$scratch/split/sweep_stride/shards" <<'PY'
import json, pathlib, sys
runs = {f.name: json.load(open(f)) for f in pathlib.Path(sys.argv[1]).glob("*.json")}
assert sorted(runs) == ["0-of-3.json", "1-of-3.json", "2-of-3.json"], sorted(runs)
assert sum(m["computed"] for m in runs.values()) == 16, runs
print("split arrays ran shards", sorted(runs))
PY
echo "slurm test: $(( $(date +%s) - start )) s"
