#!/usr/bin/env bash
# occam status and occam merge against a stand-in squeue on PATH: a task squeue lists as running
# is counted as running by both (not as missing), and a squeue that fails makes status exit
# non-zero and say so, where it would otherwise count nothing as running.
set -euo pipefail
occam="$1"
scratch="$2"
rm -rf "$scratch"
mkdir -p "$scratch/bin"
cat >"$scratch/two_cameras.toml" <<'TOML'
[experiment]
name = "two_cameras"
[scene]
object = "procedural:sphere"
eye_resolution = 16
[impostor]
resolution = 16
[intersect]
method = "curve"
[outputs]
images = false
[sweep]
"impostor.camera" = ["pinhole", "spoc"]
TOML
# Shard 0 of 2 is computed; shard 1 is what array 77's task 1 runs.
"$occam" run "$scratch/two_cameras.toml" --results "$scratch/results" --shard 0/2 >/dev/null
dir="$scratch/results/two_cameras"
mkdir -p "$dir/slurm"
echo '{"job_id":"77","offset":0,"shards":2,"array":"0-1","script":"submit-001.sbatch"}' >"$dir/slurm/jobs.jsonl"
printf '#!/bin/sh\necho "77_1 RUNNING"\n' >"$scratch/bin/squeue"
printf '#!/bin/sh\nexit 0\n' >"$scratch/bin/sacct"
chmod +x "$scratch/bin/squeue" "$scratch/bin/sacct"
export PATH="$scratch/bin:$PATH"

"$occam" status "$dir" | tee "$scratch/status.log"
grep -q "2 points: 1 finished, 0 failed, 1 running, 0 queued" "$scratch/status.log"
"$occam" merge "$dir" | tee "$scratch/merge.log"
grep -q "2 points: 1 finished, 0 failed, 1 running, 0 queued, 0 missing" "$scratch/merge.log"

printf '#!/bin/sh\necho "slurm_load_jobs error: Unable to contact slurm controller" >&2\nexit 1\n' >"$scratch/bin/squeue"
status=0
"$occam" status "$dir" >"$scratch/failed.log" 2>&1 || status=$?
cat "$scratch/failed.log"
[ "$status" -ne 0 ] || { echo "occam status exited 0 though squeue failed"; exit 1; }
grep -q "squeue failed (exit 1): slurm_load_jobs error: Unable to contact slurm controller; running and queued tasks are unknown" "$scratch/failed.log"
echo "status and merge count the running task; a failed squeue fails status"
