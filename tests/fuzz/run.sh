#!/usr/bin/env bash
# Fuzzes each target, one after the other in one process at the lowest priority, and prints its
# executions, rate, time and findings.
#   tests/fuzz/run.sh [SECONDS | -runs=N] [TARGET...]
# SECONDS (default 60) bounds each target's time; -runs=N instead runs each to N executions
# (e.g. -runs=1000000). TARGETs default to all nine. Corpora grow in build/fuzz/corpus/<target>
# (kept between runs, not committed); the full log is build/fuzz/<target>.log.
#
# Findings (crash-, leak-, oom-, timeout-, slow-unit- inputs) land in build/fuzz/findings/<target>/.
# One in occam's code is fixed and its input committed to tests/fuzz/regressions/<target>/, which
# the replay (tests/fuzz/replay.sh, CI) runs from then on. One inside Debian's assimp, which a
# mesh target runs in this process, is guarded on occam's side where a check can see it coming;
# otherwise it goes to tests/data/assimp_faults/, which load_mesh survives through its child
# process (tests/isolated_import_test.cpp).
#
# Limits: every input must finish in 10 s within 2 GiB (-timeout, -rss_limit_mb, -malloc_limit_mb).
# The descriptor target has 60 s: planning experiments/refraction.toml (32 points, each eye's view
# checked through its exit method) takes about 1 s in the release build and over 10 s under the
# sanitizers. It imports meshes in a child process as occam does, stopped past 10 s and 2 GiB; its
# per-malloc limit is raised so that a child's large allocation is the child's to fail.
# The mesh targets run assimp in this process, so they fuzz in a forked job (-fork=1) that
# records a crash, hang or out-of-memory inside assimp and goes on; their inputs are at most
# 16 KiB (-max_len), which every seed under /usr/share/assimp/models that fits is.
set -euo pipefail
cd "$(dirname "$0")/../.."
budget=(-max_total_time=60)
case "${1:-}" in
  -runs=*) budget=("$1") ; shift ;;
  [0-9]*) budget=(-max_total_time="$1") ; shift ;;
esac
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(descriptor set_value graph_ops exr mesh_obj mesh_ply mesh_gltf mesh_glb mesh_dae)
export OCCAM_MESH_TIME_LIMIT_S=10 OCCAM_MESH_MEMORY_MIB=2048
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
printf '%-12s %14s %10s %8s %s\n' target executions exec/s seconds findings
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t
  findings=build/fuzz/findings/$t
  mkdir -p "$corpus" "$findings"
  log=build/fuzz/$t.log
  extra=(-malloc_limit_mb=2048 -timeout=10)
  case "$t" in
    descriptor) extra=(-malloc_limit_mb=16384 -timeout=60) ;;
    mesh_*) extra+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -max_len=16384) ;;
  esac
  start=$(date +%s)
  nice -n 19 "build/fuzz/tests/fuzz/${t}_fuzz" "$corpus" "build/fuzz/tests/fuzz/seeds/$t" \
    "${budget[@]}" "${extra[@]}" -print_final_stats=1 -rss_limit_mb=2048 \
    -dict=tests/fuzz/dictionary.txt -artifact_prefix="$findings/" \
    >"$log" 2>&1 || true
  seconds=$(($(date +%s) - start))
  # One process reports its total; a forked run reports the running total of its jobs.
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | tail -1 | grep -oE '[0-9]+$' || true)
  [[ "${extra[*]}" == *-fork=1* ]] &&
    runs=$(grep -oE '^#[0-9]+: cov' "$log" | tail -1 | grep -oE '[0-9]+' || true)
  runs=${runs:-0}
  found=$(grep -cE '^==[0-9]+==ERROR|runtime error:|deadly signal|Test unit written' "$log" || true)
  [[ "${extra[*]}" == *-fork=1* ]] &&
    found=$(grep -oE 'oom/timeout/crash: [0-9/]+' "$log" | tail -1 || echo 'oom/timeout/crash: 0/0/0')
  printf '%-12s %14s %10s %8s %s\n' "$t" "$runs" "$((runs / (seconds > 0 ? seconds : 1)))" \
    "$seconds" "$found (log: $log, inputs: $findings/)"
done
