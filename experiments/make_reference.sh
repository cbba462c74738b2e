#!/usr/bin/env bash
# Regenerates results/reference/: each standard experiment's report, table and plots (and a
# screenshot of quickstart's report.html), and the benchmarks' JSON (medians of 3 repetitions).
# Takes about 18 minutes on 2 cores.
# With experiment names as arguments, reruns only those; `score` is the `occam score pinhole`
# table (the suite for the built-in cameras, timed and on coverage alone), `bench` the
# benchmarks, the tessellation error and the precision tables; `python_example` the figure of
# experiments/python_example.py (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset ci >/dev/null  # the build tests/run.sh makes: one folder, no rebuild between them
cmake --build --preset ci
out=results/reference
mkdir -p "$out"
names=(quickstart methods resolution spoc_occluder spoc_torus spoc_geometry spoc_params
  graph_occluder graph_torus graph_room tuned engine_baselines view_independence dynamic refraction
  refraction_bounces refraction_face_maps score bench python_example)
[ $# -gt 0 ] && names=("$@")
# The benchmarks' JSON, the tessellation error and the precision tables.
benchmarks() {
  bench=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_out_format=json)
  build/release/bench/embree_bench "${bench[@]}" --benchmark_out="$out/embree_bench.json"
  # An eye of 2048² pixels: about 3.8M reflected rays a batch, so no fixed cost poses as per ray.
  OCCAM_BENCH_EYE=2048 build/release/bench/intersect_bench "${bench[@]}" \
    --benchmark_out="$out/intersect_bench.json" \
    --benchmark_filter='(EmbreeSameRays|Vulkan/(hierarchical|curve|dda|billboard|spoc_hierarchical|spoc_curve|graph_hierarchical|graph_dda)|Cpu/(hierarchical|curve|dda|spoc_hierarchical|spoc_curve|graph_hierarchical))/tris:(10000|1000000|10000000)/res:1024/'
  build/release/bench/capture_bench "${bench[@]}" --benchmark_out="$out/capture_bench.json" \
    --benchmark_filter='RasterCapture/(pinhole|spoc_bump)/tris:(10000|100000)/res:(256|512)|RasterCapture/spoc_linear|RasterCapture/(graph_instanced|graph_per_frustum|pinhole_for_graph)/|ExactCaptureSpoc/|EmbreeRayPerTexel/'
  build/release/experiments/tessellation_error >"$out/tessellation_error.md"
  mkdir -p "$out/precision"
  build/release/experiments/precision docs/precision.md "$out/precision/cameras.csv" \
    "$out/precision/methods.csv" "$out/precision/sampled.csv"
}

for name in "${names[@]}"; do
  if [ "$name" = bench ]; then
    benchmarks
    continue
  fi
  if [ "$name" = python_example ]; then
    mkdir -p "$out/python_example"
    PYTHONPATH=build/release/python python3 experiments/python_example.py \
      --out "$out/python_example/coverage.png"
    continue
  fi
  if [ "$name" = score ]; then
    # The cache keeps points of the same code version: a rerun computes only what changed.
    build/release/occam score pinhole --cache results/score-cache --out results/score
    build/release/occam score pinhole --untimed --cache results/score-cache --out results/score-untimed
    mkdir -p "$out/score/untimed"
    cp results/score/score.md results/score/score.json results/score/score_fronts.png "$out/score/"
    cp results/score-untimed/score.md results/score-untimed/score.json \
      results/score-untimed/score_fronts.png "$out/score/untimed/"
    python3 experiments/score_table.py "$out/score/score.json" >"$out/score/table.md"
    continue
  fi
  build/release/occam run "experiments/$name.toml" --results results --force
  # Afresh, so nothing of an earlier version of the experiment stays: the report, its tables and
  # the plots it links; the links to what is not copied (each point's images, the animated
  # sequences) and to the folder's copies of docs/ made to resolve in the repository
  # (tests/cli/check_reference_links.py holds them to that).
  rm -rf "${out:?}/$name"
  python3 experiments/copy_reference.py "results/$name" "$out/$name"
  case "$name" in
    # report.html as Chromium draws it, after its images and links are checked.
    quickstart) python3 tests/cli/report_in_browser.py results/quickstart \
      --screenshot "$out/quickstart/report.png" ;;
    tuned) python3 experiments/best_setting.py results/tuned >"$out/tuned/best.md" ;;
    engine_baselines) python3 experiments/engine_table.py results/engine_baselines \
      >"$out/engine_baselines/table.md" ;;
    refraction*) python3 experiments/refraction_table.py "results/$name" >"$out/$name/table.md" ;;
  esac
done
echo "reference results: $out (${names[*]})"
