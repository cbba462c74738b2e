// Raster capture cost on Vulkan per camera, resolution and triangle count, timed on the GPU with
// timestamp queries (manual time), next to the exact capture through Embree.
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "capture/exact_capture.h"
#include "capture/raster_capture.h"
#include "vk/context.h"

namespace occam::bench {
namespace {

void BM_RasterCapture(benchmark::State& state, const char* camera_name) {
  if (!bench_context()) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  const BenchScene& s = bench_scene(size_t(state.range(0)));
  const int res = int(state.range(1));
  const auto camera = make_camera<float>(
      camera_name, place_camera(camera_name, s.scene.bounding_sphere(), {0.3, 0.4, 1.0}, res));
  RasterCapture capture(*bench_context(), camera_name, res, res);
  capture.capture(s.scene, *camera);  // shader JIT
  CaptureTiming timing;
  for (auto _ : state) {
    capture.capture(s.scene, *camera, &timing);
    state.SetIterationTime(timing.gpu_ms * 1e-3);
  }
  state.counters["wall_ms"] = timing.wall_ms;
  state.counters["triangles"] = double(s.scene.triangle_count());
  state.SetItemsProcessed(int64_t(state.iterations()) * res * res);
  state.SetLabel(bench_context()->device_name());
}

void BM_ExactCapture(benchmark::State& state) {
  const BenchScene& s = bench_scene(size_t(state.range(0)));
  const int res = int(state.range(1));
  const auto camera = make_camera<double>(
      "pinhole", place_camera("pinhole", s.scene.bounding_sphere(), {0.3, 0.4, 1.0}, res));
  for (auto _ : state)
    benchmark::DoNotOptimize(exact_capture(s.scene, *s.tracer, *camera).depth.data());
  state.SetItemsProcessed(int64_t(state.iterations()) * res * res);
}

void capture_args(benchmark::internal::Benchmark* b) {
  for (int64_t tris : {10000, 100000, 1000000})
    for (int64_t res : {256, 512, 1024}) b->Args({tris, res});
  b->ArgNames({"tris", "res"})->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_RasterCapture, pinhole, "pinhole")->Apply(capture_args)->UseManualTime();
BENCHMARK(BM_ExactCapture)->Apply(capture_args)->UseRealTime();

}  // namespace
}  // namespace occam::bench
