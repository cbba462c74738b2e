#!/usr/bin/env bash
# Fuzzes every target for SECONDS each (default 60) and prints the executions and findings of
# each. Crashing inputs land in tests/fuzz/regressions/<target>/, which the replay (ctest
# --preset fuzz, run by tests/run.sh) runs from then on: commit them with the fix.
#   tests/fuzz/run.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
shift || true
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(descriptor set_value graph_ops exr mesh_obj mesh_ply mesh_gltf mesh_glb mesh_dae)
export OCCAM_MESH_TIME_LIMIT_S=10 OCCAM_MESH_MEMORY_MIB=2048
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
printf '%-12s %14s %10s %s\n' target executions exec/s findings
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t
  mkdir -p "$corpus" "tests/fuzz/regressions/$t"
  log=build/fuzz/$t.log
  build/fuzz/tests/fuzz/${t}_fuzz "$corpus" "build/fuzz/tests/fuzz/seeds/$t" \
    -max_total_time="$seconds" -print_final_stats=1 -rss_limit_mb=4096 -malloc_limit_mb=16384 \
    -timeout=30 \
    -dict=tests/fuzz/dictionary.txt -artifact_prefix="tests/fuzz/regressions/$t/" >"$log" 2>&1 || true
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  found=$(grep -cE '^==[0-9]+==ERROR|runtime error:|deadly signal|Test unit written' "$log" || true)
  printf '%-12s %14s %10s %s\n' "$t" "$runs" "$rate" "$found (log: $log)"
done
